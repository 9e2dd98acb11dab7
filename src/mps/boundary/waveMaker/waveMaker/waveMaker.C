#include "boundary/waveMaker/waveMaker/waveMaker.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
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
    scalar bottom = std::numeric_limits<scalar>::max(), top = -bottom;
    for (std::size_t i = 0; i < c.p.size(); ++i)
    {
        if (c.p.type[i] != particleType::fluid) continue;
        const vector& x = c.p.position[i];
        if (x.x() < face || x.x() > face + 3.0 * c.l0) continue;
        bottom = std::min(bottom, x.y());
        top = std::max(top, x.y());
    }
    bottom = -comm_.max(-bottom);
    top = comm_.max(top);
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

std::string waveMaker::description() const
{
    return "paddle '" + paddle_ + "', " + motion_ + (absorber_ ? "; " + absorber_->text() : std::string());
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
        d.fail("points", "keyword 'points': " + std::to_string(points.size()) + " points for " + std::to_string(ids.size())
                             + " ids; expected one rest position for each id");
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
