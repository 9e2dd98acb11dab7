#include "functionObjects/waveGauges/waveGauges.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <iostream>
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
    for (std::size_t k = 0; k < x_.size(); ++k)
        if (const std::string outside = context.outsideDomain(vector(x_[k], 0.0), true); !outside.empty())
            throw inputError(d.whereEntry("x", k) + ": keyword 'x', entry " + std::to_string(k + 1) + ": " + outside
                             + "; expected a gauge inside it");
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

void waveGauges::writeRow(std::ostream& os, const particles& p, scalar time)
{
    std::vector<double> dry;
    for (const double x : x_)
    {
        const scalar y = surfaceHeight(p, x, l0_, comm());
        if (std::isnan(y)) dry.push_back(x);
        os << "\t" << y;
    }
    // A gauge with no water under it at the start reads NaN until water comes (a dam break's), or
    // for good (one put on the land by mistake): say so once
    if (!dryReported_ && !dry.empty() && comm().master())
    {
        std::cout << "waveGauges '" << name() << "': no water at x =";
        for (const double x : dry) std::cout << " " << x;
        std::cout << " m at t = " << time << " s; the gauge reads NaN while it is dry\n";
    }
    dryReported_ = true;
}

} // namespace mps::functionObjects
