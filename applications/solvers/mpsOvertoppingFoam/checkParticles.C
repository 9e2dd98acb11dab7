#include "mpsSolver.H"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace mps;

namespace
{
std::string format(const vector& v)
{
    std::ostringstream s;
    s << "(" << v[0];
    for (int d = 1; d < nDim; ++d) s << " " << v[d];
    s << ")";
    return s.str();
}
} // namespace

std::size_t mpsSolver::checkParticles()
{
    // This rank's particles; over several ranks the first rank's diagnosis stops every rank.
    std::vector<std::int32_t> keep;
    std::string diagnosis;
    for (std::size_t i = 0; i < particles_.owned() && diagnosis.empty(); ++i)
    {
        const bool finite = particles_.position[i].allFinite() && particles_.velocity[i].allFinite()
                            && std::isfinite(particles_.pressure[i]);
        if (!finite)
        {
            std::ostringstream s;
            s << "particle " << particles_.id[i] << " (" << name(particles_.type[i])
              << ") has a non-finite state at time " << time_ << " s: position " << format(particles_.position[i])
              << ", velocity " << format(particles_.velocity[i]) << ", pressure " << particles_.pressure[i]
              << " (try a smaller maxCo or deltaT)";
            diagnosis = s.str();
            break;
        }
        const vector& x = particles_.position[i];
        const bool outside = (x.array() < info_.domainMin.array()).any() || (x.array() > info_.domainMax.array()).any();
        if (outside && removeLeavingParticles_ && particles_.type[i] == particleType::fluid)
        {
            continue; // water leaving through an open side of the domain: removed below and counted
        }
        if (outside)
        {
            std::ostringstream s;
            s << "particle " << particles_.id[i] << " (" << name(particles_.type[i]) << ") left the domain at time "
              << time_ << " s: position " << format(x) << " outside the box " << format(info_.domainMin) << " - "
              << format(info_.domainMax) << " (speed " << particles_.velocity[i].norm()
              << " m/s; enlarge `domain` in system/particleDict or look for a blow-up)";
            diagnosis = s.str();
            break;
        }
        keep.push_back(std::int32_t(i));
    }
    if (const std::string first = comm().firstError(diagnosis); !first.empty()) throw blowUp(first);
    const std::size_t removedHere = particles_.owned() - keep.size();
    const auto removed = static_cast<std::size_t>(comm().sum(static_cast<std::int64_t>(removedHere)));
    if (removed > 0)
    {
        statistics_.removedParticles += long(removed);
        // The copies go with them (the lists are built again after this)
        if (parallel_) distribution_.dropHalo(particles_);
        if (removedHere > 0) particles_.permute(keep);
        std::cout << "Removed " << removed << " fluid particle(s) that left the domain; "
                  << statistics_.removedParticles << " in this run\n";
    }
    return removed;
}
