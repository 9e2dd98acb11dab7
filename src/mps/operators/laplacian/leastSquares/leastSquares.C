#include "operators/laplacian/leastSquares/leastSquares.H"

#include "core/parallel.H"
#include "io/dictionary.H"

#include <Eigen/Dense>

#include <cmath>

namespace mps::laplacianModels
{

namespace
{
const laplacianModel::table::add<leastSquares> registration(
    "leastSquares", "in no tutorial, not validated against the standard Laplacian on a flow (doc/waves.md)");

// The basis: nDim linear and nDim (nDim + 1) / 2 quadratic terms
constexpr int basisSize = nDim + nDim * (nDim + 1) / 2;
using basisVector = Eigen::Matrix<scalar, basisSize, 1>;
using basisMatrix = Eigen::Matrix<scalar, basisSize, basisSize>;

basisVector basis(const vector& r, scalar re)
{
    basisVector q;
    const vector s = r / re;
    int k = 0;
    for (int a = 0; a < nDim; ++a) q(k++) = s(a);
    for (int a = 0; a < nDim; ++a)
        for (int b = a; b < nDim; ++b) q(k++) = s(a) * s(b);
    return q;
}

// The fit's Laplacian: 2 / re^2 times the coefficient of each s_a^2
basisVector laplacianSelector(scalar re)
{
    basisVector e = basisVector::Zero();
    int k = nDim;
    for (int a = 0; a < nDim; ++a)
        for (int b = a; b < nDim; ++b, ++k)
            if (a == b) e(k) = 2.0 / (re * re);
    return e;
}

scalar fitWeight(scalar r, scalar re) { return r < re ? (1.0 - r / re) * (1.0 - r / re) : 0.0; }

scalar smallestEigenvalue(const basisMatrix& m)
{
    Eigen::SelfAdjointEigenSolver<basisMatrix> eigen(m, Eigen::EigenvaluesOnly);
    return eigen.eigenvalues()(0);
}

} // namespace

scalar leastSquaresFit::conditionLimitEntry(const dictionary& dict)
{
    const scalar limit = dict.getOrDefault<double>("conditionLimit", 0.2);
    if (!(limit > 0.0 && limit < 1.0))
        dict.fail("conditionLimit", "keyword 'conditionLimit': expected a value in (0, 1)");
    return limit;
}

leastSquaresFit::leastSquaresFit(scalar radius, scalar l0, scalar conditionLimit)
    : radius_(radius), conditionLimit_(conditionLimit)
{
    // M on the square (cubic) lattice of spacing l0 around a particle
    basisMatrix lattice = basisMatrix::Zero();
    const int reach = static_cast<int>(std::ceil(radius_ / l0));
    Eigen::Matrix<int, nDim, 1> index = Eigen::Matrix<int, nDim, 1>::Constant(-reach);
    for (;;)
    {
        const vector r = index.cast<scalar>() * l0;
        const scalar w = fitWeight(r.norm(), radius_);
        if (index.any() && w > 0.0)
        {
            const basisVector q = basis(r, radius_);
            lattice.noalias() += w * q * q.transpose();
        }
        int a = 0;
        for (; a < nDim && ++index(a) > reach; ++a) index(a) = -reach;
        if (a == nDim) break;
    }
    latticeEigenvalue_ = smallestEigenvalue(lattice);
}

scalar leastSquaresFit::weight(scalar r) const { return fitWeight(r, radius_); }

bool leastSquaresFit::coefficients(const particles& p, std::span<const std::int32_t> neighbours, std::size_t i,
                                   bool withWalls, scalar* a, const std::vector<std::uint8_t>* carries) const
{
    const scalar re2 = radius_ * radius_;
    // Each neighbour's basis q(r_ij) and weight w_ij, once; the weight is zero for one that does not
    // enter the fit (it carries no value, or it lies outside the radius)
    thread_local std::vector<basisVector> q;
    thread_local std::vector<scalar> w;
    q.resize(neighbours.size());
    w.assign(neighbours.size(), 0.0);
    basisMatrix moment = basisMatrix::Zero();
    for (std::size_t k = 0; k < neighbours.size(); ++k)
    {
        a[k] = 0.0;
        const particleType type = p.type[neighbours[k]];
        const vector rij = p.position[neighbours[k]] - p.position[i];
        const scalar r2 = rij.squaredNorm();
        if (!((type == particleType::fluid || (withWalls && type == particleType::wall)) && r2 < re2 && r2 > 0.0))
            continue;
        if (carries && !(*carries)[std::size_t(neighbours[k])]) continue;
        q[k] = basis(rij, radius_);
        w[k] = fitWeight(std::sqrt(r2), radius_);
        moment.noalias() += w[k] * q[k] * q[k].transpose();
    }
    // The smallest eigenvalue of M is at least the limit where M - limit I is positive definite: a
    // Cholesky factorisation tells, without the eigenvalues
    const basisMatrix shifted = moment - conditionLimit_ * latticeEigenvalue_ * basisMatrix::Identity();
    if (shifted.llt().info() != Eigen::Success) return false;
    // M is symmetric, so e^T M^-1 q = (M^-1 e)^T q
    const basisVector row = moment.ldlt().solve(laplacianSelector(radius_));
    scalar diagonal = 0.0;
    for (std::size_t k = 0; k < neighbours.size(); ++k)
    {
        if (w[k] == 0.0) continue;
        a[k] = w[k] * row.dot(q[k]);
        diagonal += a[k];
    }
    // A one-sided fit can weigh the far side negative as a whole: a PPE row would lose its
    // positive diagonal.
    if (diagonal > 0.0) return true;
    std::fill(a, a + neighbours.size(), 0.0);
    return false;
}

leastSquares::leastSquares(const dictionary& dict, const kernel::discretisation& disc)
    : fit_(disc.reLaplacian, disc.l0, leastSquaresFit::conditionLimitEntry(dict)), standard_(dict, disc)
{
}

void leastSquares::pairCoefficients(const particles& p, std::span<const std::int32_t> neighbours, std::size_t i,
                                    scalar* a) const
{
    if (!fit_.coefficients(p, neighbours, i, true, a)) standard_.pairCoefficients(p, neighbours, i, a);
}

void leastSquares::apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                         std::vector<scalar>& result) const
{
    sum(p, list, phi, result);
}

void leastSquares::apply(const particles& p, const neighbourList& list, const std::vector<vector>& phi,
                         std::vector<vector>& result) const
{
    sum(p, list, phi, result);
}

template <class Value>
void leastSquares::sum(const particles& p, const neighbourList& list, const std::vector<Value>& phi,
                       std::vector<Value>& result) const
{
    sumOverRows(p, list, phi, result,
                [&](std::size_t i, std::span<const std::int32_t> neighbours, scalar* a)
                {
                    if (p.type[i] == particleType::dummy) return false;
                    pairCoefficients(p, neighbours, i, a);
                    return true;
                });
}

} // namespace mps::laplacianModels
