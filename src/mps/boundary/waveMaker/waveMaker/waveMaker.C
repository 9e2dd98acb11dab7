#include "boundary/waveMaker/waveMaker/waveMaker.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

namespace mps
{

std::unique_ptr<waveMaker> waveMaker::New(const dictionary& waveProperties, const context& c)
{
    if (!waveProperties.found("waveMaker")) return nullptr;
    const dictionary d = waveProperties.subDict("waveMaker");
    auto maker = table::New(d.get<std::string>("type"), d, "type", d, c);
    d.checkUnknownKeys();
    maker->checkAgainstTheWater(d, c);
    maker->checkTheBedBehind(d, c);
    const std::string file = c.startName + "/uniform/waveMaker";
    const bool restart = std::filesystem::exists(c.caseDir / file);
    const dictionary state = restart ? dictionary::read(c.caseDir, file) : dictionary::parse("{}", file);
    if (maker->absorber_)
    {
        // The correction the paddle had reached, before the rest positions are taken back from it
        if (restart)
            maker->absorber_->restoreState(state.subDict("activeAbsorption"));
        else if (c.time > 0.0)
            throw inputError((c.caseDir / file).string()
                             + ": not found: the paddle's active absorption cannot restart without the correction "
                               "it had reached (this time was written without it); start from a time written "
                               "with activeAbsorption on, or set activeAbsorption: false");
        else
            maker->absorber_->start(c.p, maker->faceX(c.p), c.time);
    }
    // The rest positions as written: taken back from the positions, they would be a rounding off
    // the ones the run that wrote them goes on with
    if (restart && state.found("restPositions"))
        maker->readRestPositions(state.subDict("restPositions"), c.p);
    else
        maker->setRestPositions(c.p, c.time);
    return maker;
}

waveMaker::waveMaker(const dictionary& d, const context& c) : paddle_(d.get<std::string>("paddle"))
{
    region_ = c.p.regionIndex(paddle_);
    if (region_ < 0)
        d.fail("paddle", "keyword 'paddle': no region '" + paddle_ + "' in the particles; regions:" + c.p.regionList());
}

void waveMaker::checkAgainstTheWater(const dictionary& d, const context& c) const
{
    if (!d.found("waterDepth")) return;
    const scalar depth = d.get<scalar>("waterDepth");
    // No wave is higher than the water is deep (a solitary wave breaks at H/h of about 0.8)
    for (const char* key : {"waveHeight", "significantWaveHeight"})
    {
        if (!d.found(key)) continue;
        const scalar H = d.get<scalar>(key);
        if (H >= depth)
        {
            std::ostringstream s;
            s << "keyword '" << key << "': " << H << " m is not less than the water depth (waterDepth: " << depth
              << " m); expected a wave lower than the water is deep (a solitary wave breaks at about 0.8 h)";
            d.fail(key, s.str());
        }
    }
    // The water the paddle stands in, at a fresh start (a restart starts with waves on it): the
    // fluid within 3 l0 of the paddle's face, from half a spacing below its lowest particle to half
    // a spacing above its highest
    if (c.time > 0.0) return;
    const scalar face = faceX(c.p);
    const auto [bottom, top] = waterAtThePaddle(c.p, c.l0);
    std::ostringstream s;
    if (top < bottom)
    {
        s << "keyword 'waterDepth': " << depth << " m, but there is no water within 3 l0 in front of the paddle '"
          << paddle_ << "' (its face at x = " << face << " m); expected the paddle to stand in the water";
        d.fail("waterDepth", s.str());
    }
    const scalar measured = top - bottom + c.l0;
    if (std::abs(measured - depth) > c.l0 + 1e-9 * depth)
    {
        s << "keyword 'waterDepth': " << depth << " m, but the water in front of the paddle '" << paddle_ << "' is "
          << measured << " m deep (fluid particles from y = " << bottom << " to " << top
          << " m within 3 l0 of its face at x = " << face
          << " m, half a spacing added at each end); expected the depth of the water the paddle stands in, "
             "within a spacing";
        d.fail("waterDepth", s.str());
    }
}

std::pair<scalar, scalar> waveMaker::waterAtThePaddle(const particles& p, scalar l0) const
{
    const scalar face = faceX(p);
    scalar bottom = std::numeric_limits<scalar>::max(), top = -bottom;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        const vector& x = p.position[i];
        if (x.x() < face || x.x() > face + 3.0 * l0) continue;
        bottom = std::min(bottom, x.y());
        top = std::max(top, x.y());
    }
    return {-comm_.max(-bottom), comm_.max(top)};
}

void waveMaker::checkTheBedBehind(const dictionary& d, const context& c)
{
    if (c.time > 0.0 || !(c.endTime > c.time)) return;
    // The signal every millisecond: 400 samples in the shortest period of a sea to 2.5 fp at Tp = 1 s
    const std::size_t samples = std::clamp<std::size_t>(std::size_t(c.endTime / 1e-3), 1000, 2000000);
    scalar back = 0.0, tBack = 0.0, forth = 0.0, tForth = 0.0;
    for (std::size_t k = 0; k <= samples; ++k)
    {
        const scalar t = c.endTime * scalar(k) / scalar(samples), X = signal_->value(t);
        if (X < back) back = X, tBack = t;
        if (X > forth) forth = X, tForth = t;
    }
    std::ostringstream s;
    s << "; over the run to " << c.endTime << " s its signal X goes from " << back << " m (t = " << tBack << " s) to "
      << forth << " m (t = " << tForth << " s)" << (absorber_ ? " before the absorption's correction" : "");
    travel_ = s.str();

    // The paddle's lowest point on its face, where it is when the signal is furthest back
    const auto [bottom, top] = waterAtThePaddle(c.p, c.l0);
    if (top < bottom) return; // no water at the paddle: checkAgainstTheWater has said so where it can
    const scalar face = faceX(c.p);
    vector lowest(face, std::numeric_limits<scalar>::max());
    for (std::size_t i = 0; i < c.p.size(); ++i)
        if (c.p.region[i] == region_ && c.p.type[i] == particleType::wall && c.p.position[i].x() > face - 0.5 * c.l0)
            lowest.y() = std::min(lowest.y(), c.p.position[i].y());
    const scalar rearmost = position(restPosition(lowest, 0.0), tBack).x();
    // (Before the particles are distributed this rank holds them all.) The bed under the water: the top row of the
    // other walls, within 1.5 l0 under the lowest water at the paddle, followed back from the face while it has no gap
    std::vector<scalar> bed;
    for (std::size_t i = 0; i < c.p.size(); ++i)
    {
        const vector& x = c.p.position[i];
        if (c.p.region[i] != region_ && c.p.type[i] == particleType::wall && x.y() < bottom
            && x.y() >= bottom - 1.5 * c.l0 && x.x() <= face + c.l0)
            bed.push_back(x.x());
    }
    std::sort(bed.begin(), bed.end(), std::greater<>());
    if (bed.empty() || bed.front() < face - 1.5 * c.l0) return; // no bed under the paddle: a case of its own
    scalar end = bed.front();
    for (const scalar x : bed)
    {
        if (end - x > 1.5 * c.l0) break;
        end = x;
    }
    if (back < 0.0 && rearmost < end)
    {
        s.str("");
        s << "keyword 'paddle': the paddle '" << paddle_ << "' goes back to x = " << rearmost << " m at t = " << tBack
          << " s (its signal X = " << back << " m), but the bed under the water ends at x = " << end
          << " m (its wall particles below y = " << bottom << " m behind the face at x = " << face
          << " m); expected the bed to run on behind the paddle past where it goes back to (lengthen it in "
             "system/particleDict, or end the run before t = "
          << tBack << " s)";
        d.fail("paddle", s.str());
    }
}

std::string waveMaker::description() const
{
    return "paddle '" + paddle_ + "', " + motion_ + travel_ + (absorber_ ? "; " + absorber_->text() : std::string());
}

std::string waveMaker::state() const
{
    std::vector<std::int64_t> ids;
    for (const auto& [id, x0] : restPosition_) ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    std::ostringstream s;
    s.precision(17); // round trip
    s << "restPositions:         # of the paddle's particles, by id\n  ids: [";
    for (std::size_t k = 0; k < ids.size(); ++k) s << (k ? ", " : "") << ids[k];
    s << "]\n  points: [";
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
        const vector& x0 = restPosition_.at(ids[k]);
        s << (k ? ",\n           [" : "[");
        for (int d = 0; d < nDim; ++d) s << (d ? ", " : "") << x0[d];
        s << "]";
    }
    s << "]\n";
    if (absorber_) s << "activeAbsorption:\n" << absorber_->stateText();
    return s.str();
}

scalar waveMaker::faceX(const particles& p) const
{
    scalar face = -std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.region[i] == region_ && p.type[i] != particleType::fluid) face = std::max(face, p.position[i].x());
    return comm_.max(face);
}

void waveMaker::readRestPositions(const dictionary& d, const particles& p)
{
    const auto ids = d.get<std::vector<double>>("ids");
    const auto points = d.get<std::vector<vector>>("points");
    d.checkUnknownKeys();
    if (points.size() != ids.size())
        d.fail("points", "keyword 'points': " + std::to_string(points.size()) + " points for "
                             + std::to_string(ids.size()) + " ids; expected one rest position for each id");
    restPosition_.clear();
    for (std::size_t k = 0; k < ids.size(); ++k) restPosition_[std::int64_t(ids[k])] = points[k];
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != region_ || p.type[i] == particleType::fluid) continue;
        if (!restPosition_.count(p.id[i]))
            d.fail("ids", "keyword 'ids': no rest position for particle " + std::to_string(p.id[i]) + " of the paddle '"
                              + paddle_ + "'; expected every particle of the paddle (a file of another case?)");
    }
}

void waveMaker::setRestPositions(const particles& p, scalar t)
{
    restPosition_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != region_ || p.type[i] == particleType::fluid) continue;
        restPosition_[p.id[i]] = restPosition(p.position[i], t);
    }
}

void waveMaker::move(particles& p, scalar t)
{
    if (absorber_) absorber_->advance(p, faceX(p), t, comm_);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != region_ || p.type[i] == particleType::fluid) continue;
        const vector& x0 = restPosition_.at(p.id[i]);
        p.position[i] = position(x0, t);
        p.velocity[i] = velocity(x0, t);
    }
}

} // namespace mps
