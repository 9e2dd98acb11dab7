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

scalar waveGauges::surfaceHeight(const particles& p, scalar x, scalar l0)
{
    const scalar halfWidth = 2.0 * l0;
    scalar volume = 0.0, lowest = std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        const scalar d = std::abs(p.position[i].x() - x);
        if (d >= halfWidth) continue;
        volume += l0 * l0 * (1.0 - d / halfWidth) / halfWidth;
        lowest = std::min(lowest, p.position[i].y());
    }
    if (volume == 0.0) return std::numeric_limits<scalar>::quiet_NaN();
    return lowest - 0.5 * l0 + volume;
}

void waveGauges::writeRow(std::ostream& os, const particles& p, scalar)
{
    for (const double x : x_) os << "\t" << surfaceHeight(p, x, l0_);
}

} // namespace mps::functionObjects
