#include "boundary/waveMaker/waveMaker.H"

#include "boundary/waveMaker/waveTheory.H"
#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace mps
{

// * * * * * * * * * * * * * * * * regular * * * * * * * * * * * * * * * * //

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

// * * * * * * * * * * * * * * * * solitary * * * * * * * * * * * * * * * * //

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

// * * * * * * * * * * * * * * * * table * * * * * * * * * * * * * * * * * //

tableSignal::tableSignal(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw inputError(file.string() + ": cannot open the paddle motion file");
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo)
    {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue; // blank or comment only
        std::istringstream row(line);
        scalar t, x;
        std::string extra;
        if (!(row >> t >> x) || (row >> extra) || !std::isfinite(t) || !std::isfinite(x))
            throw inputError(file.string() + ":" + std::to_string(lineNo) + ": expected two numbers `t X` (time [s], "
                             + "paddle displacement [m]), found '" + line + "'");
        if (!t_.empty() && !(t > t_.back()))
            throw inputError(file.string() + ":" + std::to_string(lineNo) + ": time " + std::to_string(t)
                             + " does not increase (previous row: " + std::to_string(t_.back()) + ")");
        t_.push_back(t);
        x_.push_back(x);
    }
    if (t_.size() < 2) throw inputError(file.string() + ": expected at least two rows `t X`");
}

scalar tableSignal::value(scalar t) const
{
    if (t <= t_.front()) return x_.front();
    if (t >= t_.back()) return x_.back();
    const std::size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;
    const scalar s = (t - t_[i]) / (t_[i + 1] - t_[i]);
    return (1.0 - s) * x_[i] + s * x_[i + 1];
}

scalar tableSignal::rate(scalar t) const
{
    if (t < t_.front() || t >= t_.back()) return 0.0;
    const std::size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;
    return (x_[i + 1] - x_[i]) / (t_[i + 1] - t_[i]);
}

// * * * * * * * * * * * * * * * * waveMaker * * * * * * * * * * * * * * * //

waveMaker::waveMaker(kind k, std::unique_ptr<paddleSignal> signal, std::int32_t region, const vector& hinge,
                     scalar depth, std::string description)
    : kind_(k), signal_(std::move(signal)), region_(region), hinge_(hinge), depth_(depth),
      description_(std::move(description))
{
}

std::unique_ptr<waveMaker> waveMaker::New(const dictionary& waveProperties, const std::filesystem::path& caseDir,
                                          const particles& p, scalar t, scalar g)
{
    if (!waveProperties.found("waveMaker")) return nullptr;
    const dictionary d = waveProperties.subDict("waveMaker");
    const std::string type = d.getChoice("type", {"piston", "solitary", "paddleFile", "flap"});
    const std::string paddle = d.get<std::string>("paddle");
    const auto it = std::find(p.regionNames.begin(), p.regionNames.end(), paddle);
    if (it == p.regionNames.end())
    {
        std::string names;
        for (const auto& n : p.regionNames) names += " " + n;
        d.fail("paddle", "keyword 'paddle': no region '" + paddle + "' in the particles; regions:" + names);
    }
    const std::int32_t region = std::int32_t(it - p.regionNames.begin());
    auto positive = [&](const std::string& key)
    {
        const scalar v = d.get<double>(key);
        if (!(v > 0.0 && std::isfinite(v))) d.fail(key, "keyword '" + key + "': expected a positive number");
        return v;
    };

    std::unique_ptr<paddleSignal> signal;
    std::ostringstream text;
    kind k = type == "flap" ? kind::flap : kind::piston;
    vector hinge = vector::Zero();
    scalar depth = 0.0;
    if (type == "piston" || type == "flap")
    {
        const scalar H = positive("waveHeight"), T = positive("wavePeriod");
        depth = positive("waterDepth");
        const scalar rampTime = d.getOrDefault<double>("rampTime", 2.0 * T);
        if (!(rampTime >= 0.0)) d.fail("rampTime", "keyword 'rampTime': expected a number >= 0 [s]");
        const scalar kw = waveTheory::waveNumber(T, depth, g);
        const scalar kh = kw * depth;
        const scalar transfer = k == kind::flap ? waveTheory::flapTransfer(kh) : waveTheory::pistonTransfer(kh);
        const scalar stroke = H / transfer;
        if (k == kind::flap) hinge = d.get<vector>("hinge");
        signal = std::make_unique<regularSignal>(0.5 * stroke, T, rampTime);
        text << type << " (regular waves H = " << H << " m, T = " << T << " s, h = " << depth
             << " m: L = " << 2.0 * std::numbers::pi / kw << " m, kh = " << kh << ", H/S = " << transfer
             << ", stroke S = " << stroke << " m, ramp " << rampTime << " s)";
    }
    else if (type == "solitary")
    {
        const scalar H = positive("waveHeight");
        depth = positive("waterDepth");
        auto s = std::make_unique<solitarySignal>(H, depth, g);
        text << "solitary (Goring: H = " << H << " m, h = " << depth << " m, stroke " << s->value(s->duration())
             << " m over " << s->duration() << " s)";
        signal = std::move(s);
    }
    else
    {
        const std::string file = d.get<std::string>("file");
        signal = std::make_unique<tableSignal>(caseDir / file);
        text << "paddleFile (" << file << ")";
    }
    d.checkUnknownKeys();
    auto maker = std::make_unique<waveMaker>(k, std::move(signal), region, hinge, depth,
                                             "paddle '" + paddle + "', " + text.str());
    maker->setRestPositions(p, t);
    return maker;
}

scalar waveMaker::angle(scalar t) const { return kind_ == kind::flap ? std::atan(signal_->value(t) / depth_) : 0.0; }

scalar waveMaker::angleRate(scalar t) const
{
    if (kind_ != kind::flap) return 0.0;
    const scalar q = signal_->value(t) / depth_;
    return signal_->rate(t) / depth_ / (1.0 + q * q);
}

vector waveMaker::position(const vector& x0, scalar t) const
{
    if (kind_ == kind::piston) return x0 + vector(signal_->value(t), 0.0);
    const scalar th = angle(t), c = std::cos(th), s = std::sin(th);
    const vector r = x0 - hinge_;
    return hinge_ + vector(c * r.x() + s * r.y(), -s * r.x() + c * r.y());
}

vector waveMaker::velocity(const vector& x0, scalar t) const
{
    if (kind_ == kind::piston) return vector(signal_->rate(t), 0.0);
    const vector r = position(x0, t) - hinge_;
    return angleRate(t) * vector(r.y(), -r.x());
}

void waveMaker::setRestPositions(const particles& p, scalar t)
{
    restPosition_.clear();
    const scalar th = angle(t), c = std::cos(th), s = std::sin(th);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != region_ || p.type[i] == particleType::fluid) continue;
        vector x0;
        if (kind_ == kind::piston)
        {
            x0 = p.position[i] - vector(signal_->value(t), 0.0);
        }
        else
        {
            const vector r = p.position[i] - hinge_;
            x0 = hinge_ + vector(c * r.x() - s * r.y(), s * r.x() + c * r.y());
        }
        restPosition_[p.id[i]] = x0;
    }
}

void waveMaker::move(particles& p, scalar t) const
{
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != region_ || p.type[i] == particleType::fluid) continue;
        const vector& x0 = restPosition_.at(p.id[i]);
        p.position[i] = position(x0, t);
        p.velocity[i] = velocity(x0, t);
    }
}

} // namespace mps
