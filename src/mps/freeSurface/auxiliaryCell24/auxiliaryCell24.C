#include "freeSurface/auxiliaryCell24/auxiliaryCell24.H"

#include "core/parallel.H"

namespace mps::freeSurface
{

namespace
{
const sprayCriterion::table::add<auxiliaryCell24> registration("auxiliaryCell24");
}

auxiliaryCell24::auxiliaryCell24(const dictionary& dict, scalar l0) : cells_(dict, l0) {}

void auxiliaryCell24::markSpray(const particles& p, const neighbourList& list, std::vector<std::uint8_t>& spray) const
{
    spray.assign(p.size(), 0);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid || !p.freeSurface[i]) return;
                        const std::uint32_t occupied = cells_.occupancy(p, list, i, 2);
                        const int inner = auxiliaryCells::innerCount(occupied);
                        if (inner > 7) return; // not in the surface layer
                        spray[i] = inner < 2 || auxiliaryCells::largestOuterRun(occupied) < 4;
                    });
}

} // namespace mps::freeSurface
