#include "functionObjects/waveGauges.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mps::functionObjects
{

waveGauges::waveGauges(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), x_(d.get<std::vector<double>>("x")), l0_(context.l0)
{
    if (x_.empty()) d.fail("x", "keyword 'x': expected at least one gauge position [m]");
    std::ostringstream header;
    header << "# Free-surface height y [m] at the gauges (top of the water column within l0 of x, plus l0/2)\n"
           << "# Time [s]";
    for (const double x : x_) header << "\ty(x = " << x << " m) [m]";
    header << "\n";
    openFile(context, "surfaceHeight", header.str());
}

scalar waveGauges::surfaceHeight(const particles& p, scalar x, scalar l0)
{
    std::vector<scalar> ys;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] == particleType::fluid && std::abs(p.position[i].x() - x) <= l0) ys.push_back(p.position[i].y());
    }
    if (ys.empty()) return std::numeric_limits<scalar>::quiet_NaN();
    std::sort(ys.begin(), ys.end());
    std::size_t top = 0;
    while (top + 1 < ys.size() && ys[top + 1] - ys[top] <= 2.0 * l0) ++top;
    return ys[top] + 0.5 * l0;
}

void waveGauges::writeRow(std::ostream& os, const particles& p, scalar)
{
    for (const double x : x_) os << "\t" << surfaceHeight(p, x, l0_);
}

} // namespace mps::functionObjects
