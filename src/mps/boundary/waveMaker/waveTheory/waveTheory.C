#include "boundary/waveMaker/waveTheory/waveTheory.H"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mps::waveTheory
{

scalar waveNumber(scalar period, scalar depth, scalar g)
{
    if (!(period > 0.0 && depth > 0.0 && g > 0.0))
        throw std::invalid_argument("waveNumber: period, depth and g must be positive");
    const scalar omega = 2.0 * std::numbers::pi / period;
    // Both the deep-water and the shallow-water wave numbers are lower bounds of k.
    scalar k = std::max(omega * omega / g, omega / std::sqrt(g * depth));
    for (int iter = 0; iter < 100; ++iter)
    {
        const scalar t = std::tanh(k * depth);
        const scalar f = g * k * t - omega * omega;
        const scalar df = g * t + g * k * depth * (1.0 - t * t);
        const scalar step = f / df;
        k -= step;
        if (std::abs(step) < 1e-14 * k) break;
    }
    return k;
}

// Past kh = 300 cosh 2kh overflows (at about 2kh = 710); the deep-water limits differ from the
// formulas by e^-600 there.
constexpr scalar deepWater = 300.0;

scalar pistonTransfer(scalar kh)
{
    if (kh > deepWater) return 2.0;
    return 2.0 * (std::cosh(2.0 * kh) - 1.0) / (std::sinh(2.0 * kh) + 2.0 * kh);
}

scalar flapTransfer(scalar kh)
{
    if (kh > deepWater) return 2.0 * (1.0 - 1.0 / kh);
    return 4.0 * std::sinh(kh) / kh * (kh * std::sinh(kh) - std::cosh(kh) + 1.0) / (std::sinh(2.0 * kh) + 2.0 * kh);
}

} // namespace mps::waveTheory
