#include "freeSurface/auxiliaryCell8/auxiliaryCell8.H"

#include "core/parallel.H"

namespace mps::freeSurface
{

namespace
{
const freeSurfaceCriterion::table::add<auxiliaryCell8> registration("auxiliaryCell8");
}

auxiliaryCell8::auxiliaryCell8(const dictionary& dict, scalar l0) : freeSurfaceCriterion(dict, l0), l0_(l0) {}

void auxiliaryCell8::markSurfaceLayer(const particles& p, const neighbourList& list,
                                      std::vector<std::uint8_t>& layer) const
{
    layer.assign(p.size(), 0);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid || !p.freeSurface[i]) return;
                        layer[i] = emptyCellAround(p, list, i);
                    });
}

std::string auxiliaryCell8::description() const
{
    return freeSurfaceCriterion::description()
           + "; surface layer by auxiliaryCell8, d_sc = " + std::to_string(cells().cellSize() / l0_) + " l0";
}

} // namespace mps::freeSurface
