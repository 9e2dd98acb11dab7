// The velocity filter of the least-squares Laplacian: it leaves a potential flow alone on
// disordered stencils, takes the energy out of particle-scale noise, sets no condition at a wall,
// does nothing on the free surface, and checks its entries; with slip or zero-gradient walls it
// filters the layer next to a wall without slowing a flow along it.
#include "inputErrorOf.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "regularisation/leastSquaresLaplacian/leastSquaresLaplacian.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace mps;

namespace
{

const double l0 = 0.01, dt = 1e-3;
const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);

//- No particle on the free surface
particles disorderedBlock(int nx, int ny, scalar amplitude, unsigned seed)
{
    particles p = test::disorderedLattice(nx, ny, l0, amplitude, seed);
    p.freeSurface.assign(p.size(), 0);
    return p;
}

velocityFilters::leastSquaresLaplacian filterOf(const std::string& entries = "viscosity: 1e-3\n")
{
    return {dictionary::parse(entries, "system/mpsSchemes"), disc};
}

std::vector<vector> changeOf(const particles& p, const std::string& entries = "viscosity: 1e-3\n")
{
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<vector> du;
    filterOf(entries).velocityChange(p, list, dt, du);
    return du;
}

const std::string slipWalls = "viscosity: 1e-3\nwalls: slip\n";

//- A square lattice nx by ny whose bottom three rows are wall, none on the free surface
particles tankBottom(int nx, int ny)
{
    particles p = test::squareLattice(nx, ny, l0);
    p.freeSurface.assign(p.size(), 0);
    for (std::size_t i = 0; i < std::size_t(nx) * 3; ++i) p.type[i] = particleType::wall;
    return p;
}

} // namespace

TEST(leastSquaresLaplacianFilter, leavesAPotentialFlowAlone)
{
    // u = grad(x^2 - y^2 + x^3 - 3 x y^2): quadratic and harmonic, so lap u = 0; the fit is exact
    particles p = disorderedBlock(18, 16, 0.2, 11);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const scalar x = p.position[i].x(), y = p.position[i].y();
        p.velocity[i] = vector(2 * x + 3 * x * x - 3 * y * y, -2 * y - 6 * x * y);
    }
    const std::vector<vector> du = changeOf(p);
    int acted = 0;
    scalar largest = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        largest = std::max(largest, du[i].norm());
        const int column = int(i) % 18, row = int(i) / 18;
        acted += column > 0 && column < 17 && row > 0 && row < 15;
    }
    EXPECT_LT(largest, 1e-12);
    // The same particles with u = (y^2, x^2), lap u = (2, 2): the filter acts where it fits, with
    // du = dt nu_f (2, 2) exactly, and nowhere else.
    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i] = vector(p.position[i].y() * p.position[i].y(), p.position[i].x() * p.position[i].x());
    const std::vector<vector> quadratic = changeOf(p);
    int exact = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (quadratic[i] == vector::Zero()) continue;
        EXPECT_LT((quadratic[i] - vector(2e-6, 2e-6)).norm(), 1e-14) << "particle " << i;
        ++exact;
    }
    EXPECT_GE(exact, acted);
}

TEST(leastSquaresLaplacianFilter, takesTheEnergyOutOfParticleScaleNoise)
{
    particles p = disorderedBlock(18, 16, 0.15, 5);
    std::mt19937 random(3);
    std::uniform_real_distribution<scalar> noise(-0.01, 0.01);
    for (vector& u : p.velocity) u = vector(noise(random), noise(random));
    const std::vector<vector> du = changeOf(p);
    scalar before = 0.0, after = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        before += p.velocity[i].squaredNorm();
        after += (p.velocity[i] + du[i]).squaredNorm();
    }
    // nu_f dt / l0^2 = 0.01: a noise of wavenumber about pi / l0 loses about 10 % of its energy a
    // step; white noise on these stencils a few per cent.
    EXPECT_LT(after, 0.99 * before);
    EXPECT_GT(after, 0.5 * before);
}

TEST(leastSquaresLaplacianFilter, setsNoConditionAtAWallAndSkipsTheSurface)
{
    // A uniform flow along a wall: no-slip would slow the water next to it; the filter, which
    // leaves the wall out of its fit, does not. A free-surface particle is not filtered.
    particles p = test::squareLattice(16, 12, l0);
    p.freeSurface.assign(p.size(), 0);
    for (std::size_t i = 0; i < 16 * 3; ++i) p.type[i] = particleType::wall; // three rows of wall
    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i] = p.type[i] == particleType::wall ? vector::Zero() : vector(0.3, 0.0);
    const std::size_t surface = 16 * 8 + 8;
    p.freeSurface[surface] = 1;
    p.velocity[surface] = vector(0.5, 0.0);
    const std::vector<vector> du = changeOf(p);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (i == surface)
        {
            EXPECT_EQ(du[i], vector::Zero());
        }
        else if ((p.position[i] - p.position[surface]).norm() >= disc.reLaplacian)
        {
            // The surface particle's neighbours see its odd velocity; the rest nothing at all.
            EXPECT_LT(du[i].norm(), 1e-14) << "particle " << i;
        }
    }
}

TEST(leastSquaresLaplacianFilter, slipWallsFilterTheLayerNextToAWall)
{
    // Noise in the water over a bed: without the walls in the fit the first fluid row next to the
    // bed is not filtered (its stencil is cut in half); with slip walls it is.
    particles p = tankBottom(18, 14);
    std::mt19937 random(7);
    std::uniform_real_distribution<scalar> noise(-0.01, 0.01);
    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i] = p.type[i] == particleType::wall ? vector::Zero() : vector(noise(random), noise(random));
    const std::vector<vector> none = changeOf(p), slip = changeOf(p, slipWalls);
    scalar before = 0.0, afterNone = 0.0, afterSlip = 0.0;
    for (std::size_t i = 18 * 3 + 2; i < 18 * 4 - 2; ++i) // the first fluid row, off the side edges
    {
        EXPECT_EQ(none[i], vector::Zero()) << "particle " << i;
        before += p.velocity[i].squaredNorm();
        afterNone += (p.velocity[i] + none[i]).squaredNorm();
        afterSlip += (p.velocity[i] + slip[i]).squaredNorm();
    }
    EXPECT_EQ(afterNone, before);
    EXPECT_LT(afterSlip, 0.99 * before);
    const std::vector<vector> zeroGradient = changeOf(p, "viscosity: 1e-3\nwalls: zeroGradient\n");
    scalar afterZeroGradient = 0.0;
    for (std::size_t i = 18 * 3 + 2; i < 18 * 4 - 2; ++i)
        afterZeroGradient += (p.velocity[i] + zeroGradient[i]).squaredNorm();
    EXPECT_LT(afterZeroGradient, 0.99 * before);
    // Wall particles are never changed
    for (std::size_t i = 0; i < 18 * 3; ++i) EXPECT_EQ(slip[i], vector::Zero());
}

TEST(leastSquaresLaplacianFilter, slipWallsLeaveAFlowAlongAWallAlone)
{
    // A uniform flow along the bed and with the bed's own normal velocity (a bed moving up at
    // 0.2 m/s): the mirror image of the water's velocity is the water's velocity, so nothing
    // changes, but for the ends of the block, where the bed's particles lie on one side and the
    // normal leans (as it does in a corner). A flow into a bed at rest is slowed in the layer next
    // to it.
    particles p = tankBottom(16, 12);
    const vector bed(0.0, 0.2), water(0.3, 0.2);
    for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = p.type[i] == particleType::wall ? bed : water;
    const std::vector<vector> du = changeOf(p, slipWalls);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int column = int(i) % 16;
        if (column >= 3 && column <= 12)
        {
            EXPECT_LT(du[i].norm(), 1e-14) << "particle " << i;
        }
    }

    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i] = p.type[i] == particleType::wall ? vector::Zero() : vector(0.3, -0.2);
    const std::vector<vector> into = changeOf(p, slipWalls);
    const std::size_t nextToBed = 16 * 3 + 8;
    EXPECT_GT(into[nextToBed].y(), 0.0);
    EXPECT_LT(std::abs(into[nextToBed].x()), 1e-14);
    // Away from the walls' reach (the Laplacian radius) the flow is uniform: nothing
    EXPECT_LT(into[16 * 7 + 8].norm(), 1e-14);
    // zeroGradient walls only complete the fit: a uniform flow is left alone, into the wall or not
    const std::vector<vector> zeroGradient = changeOf(p, "viscosity: 1e-3\nwalls: zeroGradient\n");
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(zeroGradient[i].norm(), 1e-14) << "particle " << i;
}

TEST(leastSquaresLaplacianFilter, checksItsEntries)
{
    const std::string missing = test::inputErrorOf([] { filterOf(""); });
    EXPECT_NE(missing.find("viscosity"), std::string::npos) << missing;
    const std::string negative = test::inputErrorOf([] { filterOf("viscosity: -1e-3\n"); });
    EXPECT_NE(negative.find("system/mpsSchemes:1:"), std::string::npos) << negative;
    EXPECT_NE(negative.find("expected a value > 0"), std::string::npos) << negative;
    const std::string walls = test::inputErrorOf([] { filterOf("viscosity: 1e-3\nwalls: noSlip\n"); });
    EXPECT_NE(walls.find("system/mpsSchemes:2:"), std::string::npos) << walls;
    EXPECT_NE(walls.find("slip"), std::string::npos) << walls;
}

TEST(leastSquaresLaplacianFilter, biLaplacianLeavesAUniformCurvatureAlone)
{
    // power 2: u = (y^2, x^2) has lap u = (2, 2) everywhere, which the Laplacian filter takes for
    // noise (the test above) and the bi-Laplacian leaves alone, as it does a potential flow
    particles p = disorderedBlock(20, 18, 0.2, 13);
    for (std::size_t i = 0; i < p.size(); ++i)
        p.velocity[i] = vector(p.position[i].y() * p.position[i].y(), p.position[i].x() * p.position[i].x());
    const std::vector<vector> du = changeOf(p, "viscosity: 1e-3\npower: 2\n");
    int acted = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_LT(du[i].norm(), 1e-15) << "particle " << i;
        const int column = int(i) % 20, row = int(i) / 20;
        acted += column > 3 && column < 16 && row > 3 && row < 14;
    }
    EXPECT_GT(acted, 0);
}

TEST(leastSquaresLaplacianFilter, biLaplacianTakesTheEnergyOutOfParticleScaleNoise)
{
    particles p = disorderedBlock(18, 16, 0.15, 5);
    std::mt19937 random(3);
    std::uniform_real_distribution<scalar> noise(-0.01, 0.01);
    for (vector& u : p.velocity) u = vector(noise(random), noise(random));
    const std::vector<vector> du = changeOf(p, "viscosity: 1e-3\npower: 2\n");
    scalar before = 0.0, after = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        before += p.velocity[i].squaredNorm();
        after += (p.velocity[i] + du[i]).squaredNorm();
    }
    // About as much as the Laplacian takes (the test above): fewer particles are filtered (the second
    // fit needs first ones at its neighbours, three layers in from the block's edges)
    std::cout << "white noise: " << 100 * (1 - after / before) << " % of the energy taken out\n";
    EXPECT_LT(after, 0.995 * before);
    EXPECT_GT(after, 0.5 * before);
    // Its rate against the Laplacian's on a wave of n spacings: alike at 3 l0, where the least-squares
    // Laplacian is largest (about a quarter of k^2 there), 0.4 times at 8 l0
    for (const auto& [n, ratio] : std::vector<std::pair<int, double>>{{3, 1.0}, {8, 0.4}})
    {
        for (std::size_t i = 0; i < p.size(); ++i)
            p.velocity[i] = vector(0.0, std::sin(2 * M_PI * p.position[i].x() / (n * l0)));
        const std::vector<vector> laplacian = changeOf(p), biLaplacian = changeOf(p, "viscosity: 1e-3\npower: 2\n");
        scalar rate1 = 0.0, rate2 = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            rate1 += laplacian[i].dot(p.velocity[i]);
            rate2 += biLaplacian[i].dot(p.velocity[i]);
        }
        std::cout << "a wave of " << n << " l0: the bi-Laplacian damps it " << rate2 / rate1
                  << " times as fast as the Laplacian\n";
        EXPECT_LT(rate1, 0.0);
        EXPECT_LT(rate2, 0.0);
        EXPECT_NEAR(rate2 / rate1, ratio, 0.25 * ratio) << n << " l0";
    }
}

TEST(leastSquaresLaplacianFilter, checksItsPower)
{
    const std::string power = test::inputErrorOf([] { filterOf("viscosity: 1e-3\npower: 3\n"); });
    EXPECT_NE(power.find("system/mpsSchemes:2:"), std::string::npos) << power;
    EXPECT_NE(power.find("expected 1"), std::string::npos) << power;
}
