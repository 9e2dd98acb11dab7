#include "functionObjects/energy/energy.H"

#include "io/dictionary.H"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<energy> registration("energy");
}

energy::energy(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), mass_(context.rho * std::pow(context.l0, nDim)), g_(context.g),
      byClass_(d.getOrDefault<bool>("byClass", false)), lastEnergyField_(name + ".lastEnergy")
{
    if (!(mass_ > 0.0)) throw std::logic_error("energy: the context has no density or particle spacing");
    std::string columns = "# Time [s]\tkinetic [J/m]\tpotential [J/m]\ttotal [J/m]\tchange since the start [J/m]";
    if (byClass_) columns += "\tchange at the free surface [J/m]\tchange below it [J/m]";
    openFile(context, "energy",
             "# Mechanical energy of the fluid particles, m = rho l0^d each; potential from the origin\n" + columns
                 + "\n");
}

scalar energy::particleEnergy(const particles& p, std::size_t i) const
{
    return mass_ * (0.5 * p.velocity[i].squaredNorm() - g_.dot(p.position[i]));
}

energy::figures energy::measure(const particles& p, scalar m, const vector& g, const parallel::communicator& comm)
{
    figures f;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        f.kinetic += 0.5 * m * p.velocity[i].squaredNorm();
        f.potential -= m * g.dot(p.position[i]);
    }
    // Over the ranks (nothing to do on one)
    std::vector<double> sums{f.kinetic, f.potential};
    comm.sum(sums);
    f.kinetic = sums[0];
    f.potential = sums[1];
    return f;
}

void energy::update(particles& p, scalar, scalar)
{
    if (byClass_)
    {
        // The first call (the starting state, also of a restart) only records the energies.
        const bool first = !p.fields.found(lastEnergyField_);
        auto& last =
            first ? p.addField<scalar>(lastEnergyField_, {.written = false}) : p.fields.get<scalar>(lastEnergyField_);
        // This step's changes over the ranks
        std::vector<double> change{0.0, 0.0};
        for (std::size_t i = 0; i < p.owned(); ++i)
        {
            if (p.type[i] != particleType::fluid) continue;
            const scalar e = particleEnergy(p, i);
            if (!first) change[p.freeSurface.empty() || !p.freeSurface[i] ? 1 : 0] += e - last[i];
            last[i] = e;
        }
        comm().sum(change);
        surfaceChange_ += change[0];
        belowSurfaceChange_ += change[1];
    }
    if (started_) return;
    const figures f = measure(p, mass_, g_, comm());
    startTotal_ = f.kinetic + f.potential;
    started_ = true;
}

void energy::writeRow(std::ostream& os, const particles& p, scalar)
{
    const figures f = measure(p, mass_, g_, comm());
    const scalar total = f.kinetic + f.potential;
    os << "\t" << f.kinetic << "\t" << f.potential << "\t" << total << "\t" << total - startTotal_;
    if (byClass_) os << "\t" << surfaceChange_ << "\t" << belowSurfaceChange_;
}

std::string energy::state() const
{
    std::ostringstream os;
    os << std::setprecision(17) << "startTotal: " << startTotal_;
    if (byClass_) os << "\nsurfaceChange: " << surfaceChange_ << "\nbelowSurfaceChange: " << belowSurfaceChange_;
    return os.str();
}

void energy::restoreState(const dictionary& d)
{
    if (d.found("startTotal"))
    {
        startTotal_ = d.get<double>("startTotal");
        started_ = true;
    }
    surfaceChange_ = d.getOrDefault<double>("surfaceChange", 0.0);
    belowSurfaceChange_ = d.getOrDefault<double>("belowSurfaceChange", 0.0);
}

} // namespace mps::functionObjects
