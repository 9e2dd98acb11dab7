#include "functionObjects/pressureProbes/pressureProbes.H"

#include "io/dictionary.H"
#include "kernel/weight.H"

#include <limits>
#include <sstream>
#include <vector>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<pressureProbes> registration("pressureProbes");
}

pressureProbes::pressureProbes(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), points_(d.get<std::vector<vector>>("points")), radius_(context.radius)
{
    if (points_.empty()) d.fail("points", "keyword 'points': expected at least one point [m]");
    std::ostringstream header;
    header << "# Pressure [Pa] at the probes (kernel-weighted mean over fluid and wall particles within " << radius_
           << " m)\n"
           << "# Time [s]";
    for (const vector& x : points_) header << "\tp(" << x.x() << " " << x.y() << ") [Pa]";
    header << "\n";
    openFile(context, "p", header.str());
}

scalar pressureProbes::sample(const particles& p, const vector& x, scalar radius, const parallel::communicator& comm)
{
    scalar sumW = 0.0, sumWp = 0.0;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] == particleType::dummy) continue;
        const scalar w = kernel::weight((p.position[i] - x).norm(), radius);
        sumW += w;
        sumWp += w * p.pressure[i];
    }
    // Over the ranks (nothing to do on one)
    std::vector<double> sums{sumW, sumWp};
    comm.sum(sums);
    sumW = sums[0];
    sumWp = sums[1];
    return sumW > 0.0 ? sumWp / sumW : std::numeric_limits<scalar>::quiet_NaN();
}

void pressureProbes::writeRow(std::ostream& os, const particles& p, scalar)
{
    for (const vector& x : points_) os << "\t" << sample(p, x, radius_, comm());
}

} // namespace mps::functionObjects
