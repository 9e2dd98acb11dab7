#include "boundary/dampingZone/dampingZone.H"

#include "io/dictionary.H"

#include <cmath>
#include <numbers>

namespace mps
{

std::unique_ptr<dampingZone> dampingZone::New(const dictionary& waveProperties)
{
    if (!waveProperties.found("dampingZone")) return nullptr;
    const dictionary d = waveProperties.subDict("dampingZone");
    const scalar start = d.get<double>("start");
    const scalar end = d.get<double>("end");
    const scalar strength = d.get<double>("strength");
    if (!(end > start))
        d.fail("end", "keyword 'end': expected a value greater than start (" + std::to_string(start) + ")");
    if (!(strength >= 0.0 && std::isfinite(strength)))
        d.fail("strength", "keyword 'strength': expected a number >= 0 [1/s]");
    d.checkUnknownKeys();
    return std::make_unique<dampingZone>(start, end, strength);
}

scalar dampingZone::profile(scalar x) const
{
    if (x <= start_) return 0.0;
    if (x >= end_) return 1.0;
    const scalar s = std::sin(0.5 * std::numbers::pi * (x - start_) / (end_ - start_));
    return s * s;
}

} // namespace mps
