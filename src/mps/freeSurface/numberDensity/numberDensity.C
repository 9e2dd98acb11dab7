#include "freeSurface/numberDensity/numberDensity.H"

namespace mps::freeSurface
{

namespace
{
const freeSurfaceCriterion::table::add<numberDensity> registration("numberDensity");
}

numberDensity::numberDensity(const dictionary& dict, scalar l0) : freeSurfaceCriterion(dict, l0) {}

void numberDensity::markSurfaceLayer(const particles& p, const neighbourList&, std::vector<std::uint8_t>& layer) const
{
    for (std::size_t i = 0; i < p.size(); ++i) layer[i] = p.type[i] == particleType::fluid && p.freeSurface[i];
}

} // namespace mps::freeSurface
