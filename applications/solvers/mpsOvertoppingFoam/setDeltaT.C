#include "mpsSolver.H"

#include "core/parallel.H"
#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

using namespace mps;

scalar mpsSolver::accelerationLimit(const timeControl& control, scalar aMax) const
{
    return aMax > 0.0 ? control.maxAccelerationNumber * std::sqrt(disc_.l0 / aMax)
                      : std::numeric_limits<scalar>::infinity();
}

std::vector<mpsSolver::deltaTLimit> mpsSolver::stabilityLimits(const timeControl& control, scalar uMax,
                                                               scalar aMax) const
{
    const scalar inf = std::numeric_limits<scalar>::infinity();
    // Both explicit diffusions of the velocity: water's viscosity and the velocity filter's
    const scalar viscosity = props_.nu + (velocityFilter_ ? velocityFilter_->viscosity() : 0.0);
    return {
        {uMax > 0.0 ? control.maxCo * disc_.l0 / uMax : inf, "Courant"},
        {viscosity > 0.0 ? 0.2 * disc_.l0 * disc_.l0 / viscosity : inf, "viscous"},
        {surfaceTension_ ? surfaceTension_->capillaryDeltaT(props_.rho) : inf, "capillary"},
        {accelerationLimit(control, aMax), "acceleration"},
    };
}

scalar mpsSolver::maxFluidSpeed() const
{
    scalar uMax = 0.0;
    for (std::size_t i = 0; i < particles_.owned(); ++i)
    {
        if (particles_.type[i] == particleType::fluid) uMax = std::max(uMax, particles_.velocity[i].norm());
    }
    return comm().max(uMax);
}

void mpsSolver::setDeltaT()
{
    const auto limits = stabilityLimits(control_, maxFluidSpeed(), maxAcceleration_);
    const auto binding = std::min_element(limits.begin(), limits.end(),
                                          [](const deltaTLimit& a, const deltaTLimit& b) { return a.value < b.value; });
    scalar dt = control_.deltaT;
    deltaTLimit_ = "deltaT";
    if (control_.adjustTimeStep)
    {
        dt = binding->value;
        deltaTLimit_ = binding->name;
        // Not stability limits: the user's ceiling, and a growth limit that keeps dt from jumping
        // after a quiet spell.
        for (const deltaTLimit& other :
             {deltaTLimit{control_.maxDeltaT, "maxDeltaT"}, deltaTLimit{1.2 * unfittedDeltaT_, "growth"}})
        {
            if (other.value < dt)
            {
                dt = other.value;
                deltaTLimit_ = other.name;
            }
        }
    }
    else if (dt > binding->value)
    {
        // A fixed step the flow has outgrown: say so on every step it happens.
        std::ostringstream s;
        s << "deltaT, fixed: over the " << binding->name << " limit " << binding->value << " s";
        deltaTLimit_ = s.str();
    }
    unfittedDeltaT_ = dt;
    deltaT_ = control_.fitToWriteTime(time_, dt);
    if (deltaT_ < dt) deltaTLimit_ += ", fitted to write time";
}

bool mpsSolver::tooStiff() const
{
    return control_.adjustTimeStep && deltaT_ > accelerationLimit(control_, maxAcceleration_);
}

void mpsSolver::checkFixedDeltaT(const timeControl& control) const
{
    if (control.adjustTimeStep) return;
    // The speeds and accelerations the run will meet are not known yet. Water falling from the
    // top of its column to the bottom reaches sqrt(2 g H); it accelerates by at least g.
    const scalar g = props_.g.norm();
    scalar fluidHeight = 0.0;
    if (g > 0.0)
    {
        const vector down = props_.g / g;
        scalar lowest = std::numeric_limits<scalar>::infinity(), highest = -lowest;
        for (std::size_t i = 0; i < particles_.owned(); ++i)
        {
            if (particles_.type[i] != particleType::fluid) continue;
            const scalar depth = particles_.position[i].dot(down);
            lowest = std::min(lowest, depth);
            highest = std::max(highest, depth);
        }
        lowest = comm().min(lowest);
        highest = comm().max(highest);
        if (highest >= lowest) fluidHeight = highest - lowest;
    }
    const scalar fallSpeed = std::sqrt(2.0 * g * fluidHeight);
    const scalar uMax = std::max(maxFluidSpeed(), fallSpeed);
    const scalar aMax = std::max(maxAcceleration_, g);
    for (const deltaTLimit& limit : stabilityLimits(control, uMax, aMax))
    {
        if (!(control.deltaT > limit.value)) continue;
        std::ostringstream s;
        s << "keyword 'deltaT': " << control.deltaT << " s exceeds the " << limit.name << " limit " << limit.value
          << " s";
        if (std::string(limit.name) == "Courant" && uMax > fallSpeed)
            s << " (maxCo " << control.maxCo << " at " << uMax << " m/s, the speed of the fastest particle)";
        else if (std::string(limit.name) == "Courant")
            s << " (maxCo " << control.maxCo << " at " << uMax << " m/s, the speed of water falling the " << fluidHeight
              << " m height of the fluid)";
        else if (std::string(limit.name) == "acceleration")
            s << " (maxAccelerationNumber " << control.maxAccelerationNumber << " at " << aMax << " m/s^2)";
        s << ", so the run would not be stable; set adjustTimeStep: true, or deltaT <= " << limit.value;
        dictionary::read(caseDir_, "system/controlDict").fail("deltaT", s.str());
    }
}

void mpsSolver::measureAcceleration()
{
    // The acceleration of this step, everything included, for the next step's limit.
    const std::size_t fastest =
        indexOfLargest(particles_.owned(),
                       [&](std::size_t i)
                       {
                           if (particles_.type[i] != particleType::fluid)
                               return -std::numeric_limits<scalar>::infinity();
                           return (particles_.velocity[i] - stepStartVelocity_[i]).squaredNorm();
                       });
    scalar maxAcceleration2 = 0.0;
    std::int64_t id = -1;
    if (fastest < particles_.owned())
    {
        maxAcceleration2 = (particles_.velocity[fastest] - stepStartVelocity_[fastest]).squaredNorm();
        id = particles_.id[fastest];
    }
    if (comm().parallel())
    {
        // The largest of all ranks, and its particle (the lowest rank's on a tie)
        struct candidate
        {
            scalar a2;
            std::int64_t id;
        };
        const std::vector<candidate> all = comm().allGather(candidate{maxAcceleration2, id});
        const auto best = std::max_element(all.begin(), all.end(),
                                           [](const candidate& a, const candidate& b) { return a.a2 < b.a2; });
        maxAcceleration2 = best->a2;
        id = best->id;
    }
    if (maxAcceleration2 > 0.0) fastestAccelerated_ = id;
    maxAcceleration_ = std::sqrt(maxAcceleration2) / deltaT_;
}
