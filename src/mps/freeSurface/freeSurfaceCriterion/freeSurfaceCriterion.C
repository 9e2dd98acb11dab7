#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"

#include "core/parallel.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"

namespace mps::freeSurface
{

std::unique_ptr<freeSurfaceCriterion> freeSurfaceCriterion::New(const dictionary& dict, scalar l0)
{
    return table::New(dict.getOrDefault<std::string>("type", "numberDensity"), dict, "type", dict, l0);
}

freeSurfaceCriterion::freeSurfaceCriterion(const dictionary& dict, scalar l0)
    : beta_(dict.getOrDefault<double>("beta", 0.97)), release_(dict.getOrDefault<double>("release", beta_)),
      emptyCell_(dict.getChoice("dirichlet", {"numberDensity", "emptyCell"}, "numberDensity") == "emptyCell"),
      cells_(dict, l0)
{
    if (!(beta_ > 0.0 && beta_ < 1.0))
    {
        dict.fail("beta", "keyword 'beta': expected a threshold between 0 and 1, found " + std::to_string(beta_));
    }
    if (!(release_ >= beta_ && release_ <= 1.0))
    {
        dict.fail("release",
                  "keyword 'release': expected a threshold between beta and 1, found " + std::to_string(release_));
    }
}

void freeSurfaceCriterion::markFreeSurface(particles& p, scalar n0, const neighbourList& list) const
{
    const scalar threshold = beta_ * n0, releaseThreshold = release_ * n0;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        // Each particle reads its own flag of the last step only: no order dependence
                        const scalar limit = p.freeSurface[i] ? releaseThreshold : threshold;
                        bool surface = p.type[i] != particleType::dummy && p.numberDensity[i] < limit;
                        if (surface && emptyCell_) surface = emptyCellAround(p, list, i);
                        p.freeSurface[i] = surface;
                    });
}

std::string freeSurfaceCriterion::description() const
{
    return "p = 0 where n* < " + dictionary::text(beta_) + " n0"
           + (release_ > beta_ ? " (a flagged particle until n* >= " + dictionary::text(release_) + " n0)" : "")
           + (emptyCell_ ? " and one of the 8 auxiliary cells around is empty" : "");
}

} // namespace mps::freeSurface
