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

leastSquaresLaplacian::wallTreatment wallsOf(const std::string& name)
{
    if (name == "slip") return leastSquaresLaplacian::wallTreatment::slip;
    if (name == "zeroGradient") return leastSquaresLaplacian::wallTreatment::zeroGradient;
    return leastSquaresLaplacian::wallTreatment::none;
}

const char* nameOf(leastSquaresLaplacian::wallTreatment walls)
{
    switch (walls)
    {
    case leastSquaresLaplacian::wallTreatment::slip:
        return "slip";
    case leastSquaresLaplacian::wallTreatment::zeroGradient:
        return "zeroGradient";
    default:
        return "none";
    }
}

int powerOf(const dictionary& dict)
{
    const int power = dict.getOrDefault<int>("power", 1);
    if (power != 1 && power != 2)
        dict.fail("power", "keyword 'power': expected 1 (the Laplacian) or 2 (the bi-Laplacian)");
    return power;
}

} // namespace

leastSquaresLaplacian::leastSquaresLaplacian(const dictionary& dict, const kernel::discretisation& disc)
    : viscosity_(viscosityOf(dict)),
      fit_(disc.reLaplacian, disc.l0, laplacianModels::leastSquaresFit::conditionLimitEntry(dict)),
      walls_(wallsOf(dict.getChoice("walls", {"none", "slip", "zeroGradient"}, "none"))), power_(powerOf(dict)),
      scale2_(disc.l0 * disc.l0)
{
}

void leastSquaresLaplacian::velocityChange(const particles& p, const neighbourList& list, scalar dt,
                                           std::vector<vector>& du) const
{
    std::vector<std::uint8_t> fitted;
    laplacian(p, list, du, fitted);
    scalar factor = dt * viscosity_;
    if (power_ == 2)
    {
        // The second Laplacian reads the first at neighbours: a halo copy's is its owner's
        updateHalo(du);
        updateHalo(fitted);
        const std::vector<vector> lapU = std::move(du);
        sumOverRows(p, list, lapU, du,
                    [&](std::size_t i, std::span<const std::int32_t> neighbours, scalar* a)
                    { return fitted[i] && fit_.coefficients(p, neighbours, i, false, a, &fitted); });
        factor = -dt * viscosity_ * scale2_;
    }
    for (vector& change : du) change *= factor;
}

void leastSquaresLaplacian::laplacian(const particles& p, const neighbourList& list, std::vector<vector>& lapU,
                                      std::vector<std::uint8_t>& fitted) const
{
    fitted.assign(p.size(), 0);
    if (walls_ == wallTreatment::slip)
    {
        slipWallSum(p, list, lapU, fitted);
        return;
    }
    // zeroGradient: the walls complete the fit, and their terms u_j - u_i are zero
    sumOverRows(p, list, p.velocity, lapU,
                [&](std::size_t i, std::span<const std::int32_t> neighbours, scalar* a)
                {
                    if (p.type[i] != particleType::fluid || p.freeSurface[i]) return false;
                    const bool withWalls = walls_ == wallTreatment::zeroGradient;
                    if (!fit_.coefficients(p, neighbours, i, withWalls, a)) return false;
                    for (std::size_t k = 0; withWalls && k < neighbours.size(); ++k)
                        if (p.type[neighbours[k]] == particleType::wall) a[k] = 0.0;
                    fitted[i] = 1;
                    return true;
                });
}

void leastSquaresLaplacian::slipWallSum(const particles& p, const neighbourList& list, std::vector<vector>& sum,
                                        std::vector<std::uint8_t>& fitted) const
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
                        fitted[i] = 1;
                        // The normal from the walls to i: the mean direction of the wall
                        // neighbours, weighted as the fit weighs them
                        vector normal = vector::Zero();
                        for (std::size_t k = 0; k < neighbours.size(); ++k)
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
                            // u_j - u_i, at the mirrored velocity for a wall
                            if (p.type[j] != particleType::wall)
                                total += a[k] * (p.velocity[j] - p.velocity[i]);
                            else
                                total -= 2.0 * a[k] * (p.velocity[i] - p.velocity[j]).dot(normal) * normal;
                        }
                        sum[i] = total;
                    });
}

std::string leastSquaresLaplacian::description() const
{
    std::ostringstream s;
    s << "leastSquaresLaplacian (viscosity " << viscosity_ << " m^2/s"
      << (walls_ == wallTreatment::none ? "" : std::string(", walls ") + nameOf(walls_))
      << (power_ == 2 ? ", power 2: the bi-Laplacian" : "") << ")";
    return s.str();
}

} // namespace mps::velocityFilters
