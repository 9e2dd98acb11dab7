#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"

#include "core/parallel.H"

namespace mps::freeSurface
{

std::unique_ptr<freeSurfaceCriterion> freeSurfaceCriterion::New(const dictionary& dict, scalar l0)
{
    return table::New(dict.getOrDefault<std::string>("type", "numberDensity"), dict, "type", dict, l0);
}

freeSurfaceCriterion::freeSurfaceCriterion(const dictionary& dict) : beta_(dict.getOrDefault<double>("beta", 0.97))
{
    if (!(beta_ > 0.0 && beta_ < 1.0))
    {
        dict.fail("beta", "keyword 'beta': expected a threshold between 0 and 1, found " + std::to_string(beta_));
    }
}

void freeSurfaceCriterion::markFreeSurface(particles& p, scalar n0) const
{
    const scalar threshold = beta_ * n0;
    forEachParticle(p.size(), [&](std::size_t i)
                    { p.freeSurface[i] = p.type[i] != particleType::dummy && p.numberDensity[i] < threshold; });
}

std::string freeSurfaceCriterion::description() const { return "p = 0 where n* < " + dictionary::text(beta_) + " n0"; }

} // namespace mps::freeSurface
