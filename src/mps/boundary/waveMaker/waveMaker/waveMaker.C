#include "boundary/waveMaker/waveMaker/waveMaker.H"

#include "io/dictionary.H"

#include <algorithm>
#include <filesystem>
#include <limits>

namespace mps
{

std::unique_ptr<waveMaker> waveMaker::New(const dictionary& waveProperties, const context& c)
{
    if (!waveProperties.found("waveMaker")) return nullptr;
    const dictionary d = waveProperties.subDict("waveMaker");
    auto maker = table::New(d.get<std::string>("type"), d, "type", d, c);
    d.checkUnknownKeys();
    if (maker->absorber_)
    {
        // The correction the paddle had reached, before the rest positions are taken back from it
        const std::string file = c.startName + "/uniform/waveMaker";
        if (std::filesystem::exists(c.caseDir / file))
            maker->absorber_->restoreState(dictionary::read(c.caseDir, file).subDict("activeAbsorption"));
        else if (c.time > 0.0)
            throw inputError((c.caseDir / file).string()
                             + ": not found: the paddle's active absorption cannot restart without the correction "
                               "it had reached (this time was written without it); start from a time written "
                               "with activeAbsorption on, or set activeAbsorption: false");
        else
            maker->absorber_->start(c.p, maker->faceX(c.p), c.time);
    }
    maker->setRestPositions(c.p, c.time);
    return maker;
}

waveMaker::waveMaker(const dictionary& d, const context& c) : paddle_(d.get<std::string>("paddle"))
{
    region_ = c.p.regionIndex(paddle_);
    if (region_ < 0)
        d.fail("paddle", "keyword 'paddle': no region '" + paddle_ + "' in the particles; regions:" + c.p.regionList());
}

std::string waveMaker::description() const
{
    return "paddle '" + paddle_ + "', " + motion_ + (absorber_ ? "; " + absorber_->text() : std::string());
}

std::string waveMaker::state() const { return absorber_ ? "activeAbsorption:\n" + absorber_->stateText() : ""; }

scalar waveMaker::faceX(const particles& p) const
{
    scalar face = -std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.region[i] == region_ && p.type[i] != particleType::fluid) face = std::max(face, p.position[i].x());
    return comm_.max(face);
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
