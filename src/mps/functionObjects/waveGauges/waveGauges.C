#include "functionObjects/waveGauges/waveGauges.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<waveGauges> registration("waveGauges");
}

waveGauges::waveGauges(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), x_(d.get<std::vector<double>>("x")), l0_(context.l0)
{
    if (x_.empty()) d.fail("x", "keyword 'x': expected at least one gauge position [m]");
    std::ostringstream header;
    header << "# Free-surface height y [m] at the gauges (volume of water over the bed within 2 l0 of x)\n"
           << "# Time [s]";
    for (const double x : x_) header << "\ty(x = " << x << " m) [m]";
    header << "\n";
    openFile(context, "surfaceHeight", header.str());
}

namespace
{

struct column
{
    scalar volume = 0.0, lowest = std::numeric_limits<scalar>::max();
};

column columnAt(const particles& p, scalar x, scalar l0, const parallel::communicator& comm)
{
    const scalar halfWidth = 2.0 * l0;
    column c;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        const scalar d = std::abs(p.position[i].x() - x);
        if (d >= halfWidth) continue;
        c.volume += l0 * l0 * (1.0 - d / halfWidth) / halfWidth;
        c.lowest = std::min(c.lowest, p.position[i].y());
    }
    // Over the ranks (nothing to do on one)
    c.volume = comm.sum(c.volume);
    c.lowest = comm.min(c.lowest);
    return c;
}

} // namespace

scalar waveGauges::surfaceHeight(const particles& p, scalar x, scalar l0, const parallel::communicator& comm)
{
    const column c = columnAt(p, x, l0, comm);
    if (c.volume == 0.0) return std::numeric_limits<scalar>::quiet_NaN();
    return c.lowest - 0.5 * l0 + c.volume;
}

scalar waveGauges::waterColumn(const particles& p, scalar x, scalar l0, const parallel::communicator& comm)
{
    return columnAt(p, x, l0, comm).volume;
}

void waveGauges::writeRow(std::ostream& os, const particles& p, scalar)
{
    for (const double x : x_) os << "\t" << surfaceHeight(p, x, l0_, comm());
}

} // namespace mps::functionObjects
