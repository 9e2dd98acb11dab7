// The least-squares Laplacian: exact for a quadratic field on disordered and truncated stencils
// (the standard one is not), the standard one on a line of particles, and a nonsymmetric PPE
// matrix that CG is not asked to solve.
#include "inputErrorOf.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/leastSquares/leastSquares.H"
#include "operators/laplacian/standard/standard.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

using namespace mps;

namespace
{

const dictionary noEntries = dictionary::parse("", "system/mpsSchemes");

//- Largest relative error of the Laplacian of phi = 1 + 2x - y + 3x^2 - 4xy + 5y^2 (lap = 16) over
//  the particles at least `margin` l0 inside an nx x ny block, and the number of them
std::pair<double, int> quadraticFieldError(const particles& p, const kernel::discretisation& disc,
                                           const laplacianModel& laplacian, int nx, int ny, double margin)
{
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const scalar x = p.position[i].x(), y = p.position[i].y();
        phi[i] = 1.0 + 2.0 * x - y + 3.0 * x * x - 4.0 * x * y + 5.0 * y * y;
    }
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<scalar> lap;
    laplacian.apply(p, list, phi, lap);
    double largest = 0.0;
    int counted = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        const int i = int(k) % nx, j = int(k) / nx;
        if (i < margin || j < margin || i > nx - 1 - margin || j > ny - 1 - margin) continue;
        largest = std::max(largest, std::abs(lap[k] - 16.0) / 16.0);
        ++counted;
    }
    return {largest, counted};
}

} // namespace

TEST(leastSquaresLaplacian, quadraticFieldIsExactOnDisorderedStencils)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const laplacianModels::leastSquares leastSquares(noEntries, disc);
    const laplacianModels::standard standard(noEntries, disc);
    for (const double amplitude : {0.1, 0.2})
    {
        const particles p = test::disorderedLattice(18, 16, l0, amplitude, 5);
        const auto [error, counted] = quadraticFieldError(p, disc, leastSquares, 18, 16, 4);
        EXPECT_GT(counted, 50);
        EXPECT_LT(error, 1e-9) << "perturbation " << amplitude << " l0";
        // The standard Laplacian is off by a good part of the value on the same stencils.
        EXPECT_GT(quadraticFieldError(p, disc, standard, 18, 16, 4).first, 0.2)
            << "perturbation " << amplitude << " l0";
    }
}

TEST(leastSquaresLaplacian, quadraticFieldIsExactOnTruncatedStencils)
{
    // Every particle one layer in from the edges of the block fits as well (the stencils cut 1 l0
    // from their centre, the corners' too). The outermost layer keeps the standard coefficients (a
    // one-sided fit: see everyRowKeepsAPositiveDiagonal), and is off.
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::disorderedLattice(14, 12, l0, 0.15, 3);
    const laplacianModels::leastSquares leastSquares(noEntries, disc);
    const auto [error, counted] = quadraticFieldError(p, disc, leastSquares, 14, 12, 1);
    EXPECT_EQ(counted, 12 * 10);
    EXPECT_LT(error, 1e-9);
    EXPECT_GT(quadraticFieldError(p, disc, leastSquares, 14, 12, 0).first, 0.5);
}

TEST(leastSquaresLaplacian, aLineOfParticlesFallsBackToTheStandardCoefficients)
{
    // A one-dimensional stencil cannot fit a quadratic in two dimensions.
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::squareLattice(9, 1, l0);
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    const auto neighbours = list.neighbours(4);
    std::vector<scalar> a(neighbours.size()), b(neighbours.size());
    laplacianModels::leastSquares(noEntries, disc).pairCoefficients(p, neighbours, 4, a.data());
    laplacianModels::standard(noEntries, disc).pairCoefficients(p, neighbours, 4, b.data());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_DOUBLE_EQ(a[k], b[k]);
}

TEST(leastSquaresLaplacian, isNotSymmetricAndChecksItsEntry)
{
    const kernel::discretisation disc(0.01, 2.1, 2.1, 3.1);
    EXPECT_FALSE(laplacianModels::leastSquares(noEntries, disc).symmetric());
    EXPECT_TRUE(laplacianModels::standard(noEntries, disc).symmetric());
    const std::string error = test::inputErrorOf(
        [&] { laplacianModels::leastSquares(dictionary::parse("conditionLimit: 1.5\n", "system/mpsSchemes"), disc); });
    EXPECT_NE(error.find("system/mpsSchemes:1:"), std::string::npos) << error;
    EXPECT_NE(error.find("expected a value in (0, 1)"), std::string::npos) << error;
}

TEST(leastSquaresLaplacian, everyRowKeepsAPositiveDiagonal)
{
    // A one-sided fit (the outermost layer of a block, at a low condition limit) can sum to less
    // than zero; such rows keep the standard coefficients, so that the PPE diagonal stays positive.
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::squareLattice(15, 15, l0);
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    for (const char* entries : {"", "conditionLimit: 0.01\n"})
    {
        const laplacianModels::leastSquares leastSquares(dictionary::parse(entries, "system/mpsSchemes"), disc);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const auto neighbours = list.neighbours(i);
            std::vector<scalar> a(neighbours.size());
            leastSquares.pairCoefficients(p, neighbours, i, a.data());
            scalar diagonal = 0.0;
            for (const scalar c : a) diagonal += c;
            EXPECT_GT(diagonal, 0.0) << "particle " << i << ", " << entries;
        }
    }
}
