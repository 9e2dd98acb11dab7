// The MPS operators on an interior lattice particle: exact for the fields they are built for.
#include "io/dictionary.H"
#include "operators/laplacian/standard/standard.H"
#include "operators/operators.H"
#include "pressure/gradient/minimumPressure/minimumPressure.H"
#include "pressure/gradient/plain/plain.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace mps;

namespace
{

struct latticeFixture : ::testing::Test
{
    static constexpr int side = 15;
    static constexpr double l0 = 0.02;
    kernel::discretisation disc{l0, 2.1, 2.1, 3.1};
    particles p = test::squareLattice(side, side, l0);
    neighbourList list;
    //- The middle particle: its full neighbourhood lies inside the lattice
    std::size_t centre = (side / 2) * side + side / 2;

    //- The models of a case that names no coefficients
    const dictionary noEntries = dictionary::parse("", "system/mpsSchemes");
    const pressureGradients::plain plainGradient{noEntries, disc};
    const pressureGradients::minimumPressure minimumPressureGradient{noEntries, disc};
    const laplacianModels::standard laplacian{noEntries, disc};

    void SetUp() override { list.build(p.position, disc.largestRadius()); }
};

} // namespace

TEST_F(latticeFixture, numberDensityOfInteriorParticleIsN0)
{
    std::vector<scalar> n;
    operators::numberDensity(p, list, disc.reNumberDensity, n);
    EXPECT_NEAR(n[centre], disc.numberDensity.n0, 1e-12);
    // A corner particle sees about a quarter of the neighbourhood.
    EXPECT_LT(n[0], 0.5 * disc.numberDensity.n0);
}

TEST_F(latticeFixture, plainGradientOfLinearFieldIsExact)
{
    const vector slope(3.0, -1.5);
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 2.0 + slope.dot(p.position[i]);
    std::vector<vector> grad;
    plainGradient.apply(p, list, phi, grad);
    EXPECT_NEAR(grad[centre].x(), slope.x(), 1e-12);
    EXPECT_NEAR(grad[centre].y(), slope.y(), 1e-12);
}

TEST_F(latticeFixture, minimumPressureGradientPushesAwayFromHighPressure)
{
    // p_hat_i is the smallest neighbour value, so every term (p_j - p_hat_i) >= 0: the particle
    // is pushed away from all neighbours in proportion to their excess, here along the slope.
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 100.0 * p.position[i].x();
    std::vector<vector> plain, minimum;
    plainGradient.apply(p, list, phi, plain);
    minimumPressureGradient.apply(p, list, phi, minimum);
    EXPECT_GT(minimum[centre].x(), plain[centre].x());
    EXPECT_NEAR(minimum[centre].y(), 0.0, 1e-9);
}

TEST_F(latticeFixture, divergenceOfLinearFieldIsExact)
{
    std::vector<vector> u(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const vector& x = p.position[i];
        u[i] = vector(0.5 + 2.0 * x.x() - 3.0 * x.y(), 4.0 * x.x() - 1.25 * x.y()); // div = 0.75
    }
    std::vector<scalar> div;
    operators::divergence(p, list, u, disc.reGradient, disc.gradient.n0, div);
    EXPECT_NEAR(div[centre], 0.75, 1e-12);
}

TEST_F(latticeFixture, numberDensityRateIsTheTimeDerivativeOfTheNumberDensity)
{
    // -(1/n0) dn/dt from moving the particles a small step along u, against the operator.
    particles q = p;
    std::vector<vector> u(q.size());
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        const vector& x = q.position[i];
        u[i] = vector(std::sin(40.0 * x.y()) + 2.0 * x.x(), std::cos(30.0 * x.x()) - x.y() * x.y());
    }
    std::vector<scalar> rate, before, after;
    operators::numberDensityRateDivergence(q, list, u, disc.reNumberDensity, disc.numberDensity.n0, rate);
    operators::numberDensity(q, list, disc.reNumberDensity, before);
    const scalar dt = 1e-7;
    for (std::size_t i = 0; i < q.size(); ++i) q.position[i] += dt * u[i];
    operators::numberDensity(q, list, disc.reNumberDensity, after);
    const scalar expected = -(after[centre] - before[centre]) / (dt * disc.numberDensity.n0);
    EXPECT_NEAR(rate[centre], expected, 1e-5 * std::abs(expected) + 1e-9);
    EXPECT_GT(std::abs(expected), 0.1);
}

TEST_F(latticeFixture, laplacianOfQuadraticFieldIsExact)
{
    std::vector<scalar> phi(p.size());
    std::vector<vector> u(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const vector& x = p.position[i];
        phi[i] = 1.0 + 2.0 * x.x() - x.y() + 3.0 * x.squaredNorm(); // lap = 12
        u[i] = vector(x.x() * x.x(), 5.0 * x.y() * x.y());          // lap = (2, 10)
    }
    std::vector<scalar> lap;
    laplacian.apply(p, list, phi, lap);
    EXPECT_NEAR(lap[centre], 12.0, 1e-9);
    std::vector<vector> lapU;
    laplacian.apply(p, list, u, lapU);
    EXPECT_NEAR(lapU[centre].x(), 2.0, 1e-9);
    EXPECT_NEAR(lapU[centre].y(), 10.0, 1e-9);
}

TEST_F(latticeFixture, dummyParticlesCountInNumberDensityOnly)
{
    std::vector<scalar> phi(p.size(), 0.0);
    // Make the row below the centre dummy and give it a huge value: the Laplacian must not see it.
    for (int i = 0; i < side; ++i)
    {
        const std::size_t k = (side / 2 - 1) * side + i;
        p.type[k] = particleType::dummy;
        phi[k] = 1e6;
    }
    std::vector<scalar> lap, n;
    laplacian.apply(p, list, phi, lap);
    EXPECT_EQ(lap[centre], 0.0);
    operators::numberDensity(p, list, disc.reNumberDensity, n);
    EXPECT_NEAR(n[centre], disc.numberDensity.n0, 1e-12);
}
