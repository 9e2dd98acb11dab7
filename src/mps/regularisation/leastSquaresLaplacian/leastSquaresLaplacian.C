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
      fit_(disc.reLaplacian, disc.l0, laplacianModels::leastSquaresFit::conditionLimitEntry(dict)),
      walls_(dict.getChoice("walls", {"none", "slip", "zeroGradient"}, "none"))
{
}

void leastSquaresLaplacian::velocityChange(const particles& p, const neighbourList& list, scalar dt,
                                           std::vector<vector>& du) const
{
    if (walls_ != "none")
        wallSum(p, list, du);
    else
        sumOverRows(p, list, p.velocity, du,
                    [&](std::size_t i, std::span<const std::int32_t> neighbours, scalar* a)
                    {
                        if (p.type[i] != particleType::fluid || p.freeSurface[i]) return false;
                        return fit_.coefficients(p, neighbours, i, false, a);
                    });
    const scalar factor = dt * viscosity_;
    for (vector& change : du) change *= factor;
}

void leastSquaresLaplacian::wallSum(const particles& p, const neighbourList& list, std::vector<vector>& sum) const
{
    sum.assign(p.size(), vector::Zero());
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid || p.freeSurface[i]) return;
                        const auto neighbours = list.neighbours(i);
                        thread_local std::vector<scalar> a;
                        a.resize(neighbours.size());
                        if (!fit_.coefficients(p, neighbours, i, true, a.data())) return;
                        // The normal from the walls to i (slip): the mean direction of the wall
                        // neighbours, weighted as the fit weighs them
                        const bool slip = walls_ == "slip";
                        vector normal = vector::Zero();
                        for (std::size_t k = 0; slip && k < neighbours.size(); ++k)
                        {
                            if (a[k] == 0.0 || p.type[neighbours[k]] != particleType::wall) continue;
                            const vector fromWall = p.position[i] - p.position[neighbours[k]];
                            normal += fit_.weight(fromWall.norm()) * fromWall.normalized();
                        }
                        if (normal != vector::Zero()) normal.normalize();
                        vector total = vector::Zero();
                        for (std::size_t k = 0; k < neighbours.size(); ++k)
                        {
                            if (a[k] == 0.0) continue;
                            const std::int32_t j = neighbours[k];
                            // u_j - u_i: for a wall the mirrored velocity's (slip), or zero
                            // (zeroGradient: the wall only completes the fit)
                            if (p.type[j] != particleType::wall)
                                total += a[k] * (p.velocity[j] - p.velocity[i]);
                            else if (slip)
                                total -= 2.0 * a[k] * (p.velocity[i] - p.velocity[j]).dot(normal) * normal;
                        }
                        sum[i] = total;
                    });
}

std::string leastSquaresLaplacian::description() const
{
    std::ostringstream s;
    s << "leastSquaresLaplacian (viscosity " << viscosity_ << " m^2/s" << (walls_ == "none" ? "" : ", walls " + walls_)
      << ")";
    return s.str();
}

} // namespace mps::velocityFilters
