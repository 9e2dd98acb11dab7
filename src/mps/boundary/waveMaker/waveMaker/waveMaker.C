#include "boundary/waveMaker/waveMaker/waveMaker.H"

#include <algorithm>

namespace mps
{

std::unique_ptr<waveMaker> waveMaker::New(const dictionary& waveProperties, const context& c)
{
    if (!waveProperties.found("waveMaker")) return nullptr;
    const dictionary d = waveProperties.subDict("waveMaker");
    auto maker = table::New(d.get<std::string>("type"), d, "type", d, c);
    d.checkUnknownKeys();
    maker->setRestPositions(c.p, c.time);
    return maker;
}

waveMaker::waveMaker(const dictionary& d, const context& c) : paddle_(d.get<std::string>("paddle"))
{
    const auto it = std::find(c.p.regionNames.begin(), c.p.regionNames.end(), paddle_);
    if (it == c.p.regionNames.end())
    {
        std::string names;
        for (const auto& n : c.p.regionNames) names += " " + n;
        d.fail("paddle", "keyword 'paddle': no region '" + paddle_ + "' in the particles; regions:" + names);
    }
    region_ = std::int32_t(it - c.p.regionNames.begin());
}

std::string waveMaker::description() const { return "paddle '" + paddle_ + "', " + motion_; }

void waveMaker::setRestPositions(const particles& p, scalar t)
{
    restPosition_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != region_ || p.type[i] == particleType::fluid) continue;
        restPosition_[p.id[i]] = restPosition(p.position[i], t);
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
