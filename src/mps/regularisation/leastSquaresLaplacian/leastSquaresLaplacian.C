#include "regularisation/leastSquaresLaplacian/leastSquaresLaplacian.H"

#include "core/parallel.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"

#include <sstream>

namespace mps::velocityFilters
{

namespace
{
const velocityFilter::table::add<leastSquaresLaplacian> registration("leastSquaresLaplacian");

scalar viscosityOf(const dictionary& dict)
{
    const scalar nu = dict.get<double>("viscosity");
    if (!(nu > 0.0 && std::isfinite(nu))) dict.fail("viscosity", "keyword 'viscosity': expected a value > 0 [m^2/s]");
    return nu;
}

} // namespace

leastSquaresLaplacian::leastSquaresLaplacian(const dictionary& dict, const kernel::discretisation& disc)
    : viscosity_(viscosityOf(dict)),
      fit_(disc.reLaplacian, disc.l0, laplacianModels::leastSquaresFit::conditionLimitEntry(dict))
{
}

void leastSquaresLaplacian::velocityChange(const particles& p, const neighbourList& list, scalar dt,
                                           std::vector<vector>& du) const
{
    sumOverRows(p, list, p.velocity, du,
                [&](std::size_t i, std::span<const std::int32_t> neighbours, scalar* a)
                {
                    if (p.type[i] != particleType::fluid || p.freeSurface[i]) return false;
                    return fit_.coefficients(p, neighbours, i, false, a);
                });
    const scalar factor = dt * viscosity_;
    for (vector& change : du) change *= factor;
}

std::string leastSquaresLaplacian::description() const
{
    std::ostringstream s;
    s << "leastSquaresLaplacian (viscosity " << viscosity_ << " m^2/s)";
    return s.str();
}

} // namespace mps::velocityFilters
