#include "boundary/waveMaker/solitary/solitary.H"

#include <cmath>
#include <sstream>

namespace mps
{

solitarySignal::solitarySignal(scalar waveHeight, scalar depth, scalar g)
    : H_(waveHeight), h_(depth), c_(std::sqrt(g * (depth + waveHeight))),
      kappa_(std::sqrt(3.0 * waveHeight / (4.0 * depth * depth * depth)))
{
    // Goring (1978): the paddle moves for about 2 (3.8 + H/h) / (kappa c).
    const scalar duration = 2.0 * (3.8 + H_ / h_) / (kappa_ * c_);
    const int n = 4000;
    dt_ = duration / n;
    x_.assign(n + 1, 0.0);
    v_.assign(n + 1, 0.0);
    v_[0] = odeRate(0.0, 0.0);
    for (int i = 0; i < n; ++i)
    {
        const scalar t = i * dt_, X = x_[i];
        const scalar k1 = odeRate(X, t);
        const scalar k2 = odeRate(X + 0.5 * dt_ * k1, t + 0.5 * dt_);
        const scalar k3 = odeRate(X + 0.5 * dt_ * k2, t + 0.5 * dt_);
        const scalar k4 = odeRate(X + dt_ * k3, t + dt_);
        x_[i + 1] = X + dt_ / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        v_[i + 1] = odeRate(x_[i + 1], t + dt_);
    }
}

scalar solitarySignal::odeRate(scalar X, scalar t) const
{
    const scalar s = 1.0 / std::cosh(kappa_ * (c_ * t - X) - 3.8);
    const scalar eta = H_ * s * s;
    return c_ * eta / (h_ + eta);
}

scalar solitarySignal::value(scalar t) const
{
    if (t <= 0.0) return 0.0;
    const std::size_t i = std::size_t(t / dt_);
    if (i + 1 >= x_.size()) return x_.back();
    // Cubic Hermite between the RK4 nodes: position and rate continuous.
    const scalar s = t / dt_ - scalar(i), s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * x_[i] + (s3 - 2 * s2 + s) * dt_ * v_[i] + (-2 * s3 + 3 * s2) * x_[i + 1]
           + (s3 - s2) * dt_ * v_[i + 1];
}

scalar solitarySignal::rate(scalar t) const
{
    if (t <= 0.0) return v_.front();
    const std::size_t i = std::size_t(t / dt_);
    if (i + 1 >= x_.size()) return 0.0;
    const scalar s = t / dt_ - scalar(i), s2 = s * s;
    return ((6 * s2 - 6 * s) * x_[i] + (-6 * s2 + 6 * s) * x_[i + 1]) / dt_ + (3 * s2 - 4 * s + 1) * v_[i]
           + (3 * s2 - 2 * s) * v_[i + 1];
}

} // namespace mps

namespace mps::waveMakers
{

namespace
{
const waveMaker::table::add<solitary> registration("solitary");
}

solitary::solitary(const dictionary& dict, const context& c) : piston(dict, c, signalOnly{})
{
    const scalar H = positiveEntry(dict, "waveHeight");
    const scalar depth = positiveEntry(dict, "waterDepth");
    auto s = std::make_unique<solitarySignal>(H, depth, c.g);
    std::ostringstream text;
    text << "solitary (Goring: H = " << H << " m, h = " << depth << " m, stroke " << s->value(s->duration())
         << " m over " << s->duration() << " s)";
    motion_ = text.str();
    signal_ = std::move(s);
}

} // namespace mps::waveMakers
