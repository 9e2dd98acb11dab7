#include "functionObjects/incompressibility/incompressibility.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<incompressibility> registration("incompressibility");
}

incompressibility::incompressibility(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), n0_(context.n0)
{
    if (!(n0_ > 0.0)) throw std::logic_error("incompressibility: the context has no number density n0");
    openFile(context, "incompressibility",
             "# Number-density error |n* - n0| / n0 over interior fluid particles (not free surface), and the\n"
             "# bulk water volume V = N l0^d n0 / <n*> against the start V0 = N0 l0^d\n"
             "# Time [s]\tmean |n*-n0|/n0 [-]\tmax |n*-n0|/n0 [-]\tinterior particles [-]\tV/V0 - 1 [-]\n");
}

incompressibility::figures incompressibility::measure(const particles& p, scalar n0, std::size_t n0Fluid,
                                                      const parallel::communicator& comm)
{
    figures f;
    scalar sumError = 0.0, sumN = 0.0;
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        ++fluid;
        if (p.freeSurface[i]) continue;
        const scalar error = std::abs(p.numberDensity[i] - n0) / n0;
        sumError += error;
        f.maxError = std::max(f.maxError, error);
        sumN += p.numberDensity[i];
        ++f.interior;
    }
    // Over the ranks (nothing to do on one)
    std::vector<double> sums{sumError, sumN, double(fluid), double(f.interior)};
    comm.sum(sums);
    sumError = sums[0];
    sumN = sums[1];
    fluid = std::size_t(sums[2]);
    f.interior = std::size_t(sums[3]);
    f.maxError = comm.max(f.maxError);
    if (f.interior > 0)
    {
        f.meanError = sumError / scalar(f.interior);
        const scalar meanN = sumN / scalar(f.interior);
        // V / V0 = (N l0^d n0 / <n*>) / (N0 l0^d)
        f.volumeChange = n0Fluid > 0 ? scalar(fluid) / scalar(n0Fluid) * n0 / meanN - 1.0 : 0.0;
    }
    return f;
}

void incompressibility::update(particles& p, scalar, scalar dt)
{
    if (startFluid_ == 0) startFluid_ = std::size_t(comm().sum(std::int64_t(p.count(particleType::fluid))));
    afterStep_ = dt > 0.0;
}

void incompressibility::writeRow(std::ostream& os, const particles& p, scalar)
{
    if (!afterStep_)
    {
        // The starting state has had no predicted step, so there is no n* yet.
        os << "\tnan\tnan\t0\tnan";
        return;
    }
    const figures f = measure(p, n0_, startFluid_, comm());
    os << "\t" << f.meanError << "\t" << f.maxError << "\t" << f.interior << "\t" << f.volumeChange;
}

std::string incompressibility::state() const
{
    std::ostringstream os;
    os << "startFluidParticles: " << startFluid_;
    return os.str();
}

void incompressibility::restoreState(const dictionary& d)
{
    startFluid_ = static_cast<std::size_t>(d.getOrDefault<long>("startFluidParticles", 0));
}

} // namespace mps::functionObjects
