#include "boundary/waveMaker/paddleSignal/paddleSignal.H"

#include "boundary/waveMaker/waveTheory/waveTheory.H"
#include "io/dictionary.H"

#include <cmath>
#include <numbers>
#include <sstream>

namespace mps
{

regularSignal::regularSignal(scalar amplitude, scalar period, scalar rampTime)
    : amplitude_(amplitude), omega_(2.0 * std::numbers::pi / period), rampTime_(rampTime)
{
}

scalar regularSignal::value(scalar t) const
{
    if (t <= 0.0) return 0.0;
    const scalar ramp = t < rampTime_ ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / rampTime_)) : 1.0;
    return ramp * amplitude_ * std::sin(omega_ * t);
}

scalar regularSignal::rate(scalar t) const
{
    if (t <= 0.0) return 0.0;
    scalar ramp = 1.0, rampRate = 0.0;
    if (t < rampTime_)
    {
        const scalar a = std::numbers::pi / rampTime_;
        ramp = 0.5 * (1.0 - std::cos(a * t));
        rampRate = 0.5 * a * std::sin(a * t);
    }
    return amplitude_ * (rampRate * std::sin(omega_ * t) + ramp * omega_ * std::cos(omega_ * t));
}

scalar positiveEntry(const dictionary& d, const std::string& key)
{
    const scalar v = d.get<double>(key);
    if (!(v > 0.0 && std::isfinite(v))) d.fail(key, "keyword '" + key + "': expected a positive number");
    return v;
}

regularWave regularWave::read(const dictionary& d, scalar g, scalar (*transferFunction)(scalar kh))
{
    regularWave w;
    w.height = positiveEntry(d, "waveHeight");
    w.period = positiveEntry(d, "wavePeriod");
    w.depth = positiveEntry(d, "waterDepth");
    w.rampTime = d.getOrDefault<double>("rampTime", 2.0 * w.period);
    if (!(w.rampTime >= 0.0)) d.fail("rampTime", "keyword 'rampTime': expected a number >= 0 [s]");
    w.waveNumber = waveTheory::waveNumber(w.period, w.depth, g);
    w.transfer = transferFunction(w.waveNumber * w.depth);
    w.stroke = w.height / w.transfer;
    return w;
}

std::unique_ptr<paddleSignal> regularWave::signal() const
{
    return std::make_unique<regularSignal>(0.5 * stroke, period, rampTime);
}

std::string regularWave::text() const
{
    std::ostringstream text;
    text << "regular waves H = " << height << " m, T = " << period << " s, h = " << depth
         << " m: L = " << 2.0 * std::numbers::pi / waveNumber << " m, kh = " << waveNumber * depth
         << ", H/S = " << transfer << ", stroke S = " << stroke << " m, ramp " << rampTime << " s";
    return text.str();
}

} // namespace mps
