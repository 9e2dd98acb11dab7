// Assembly of the pressure Poisson equation on small known layouts.
#include "core/parallel.H"
#include "neighbour/neighbourList.H"
#include "pressure/poissonSystem.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace mps;

namespace
{

struct assembled
{
    pressure::poissonSystem system;
    std::map<std::pair<int, int>, double> entries;
};

assembled assembleOn(const particles& p, const kernel::discretisation& disc, const pressure::sourceSettings& s,
                     double rho, double dt)
{
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    assembled a{pressure::assemble(p, list, disc, s, rho, dt), {}};
    for (std::size_t r = 0; r < a.system.size(); ++r)
    {
        for (auto k = a.system.rowOffsets[r]; k < a.system.rowOffsets[r + 1]; ++k)
            a.entries[{static_cast<int>(r), a.system.columns[k]}] = a.system.values[k];
    }
    return a;
}

} // namespace

// A 9 x 9 block whose outer ring is free surface: 81 rows, 49 of them unknowns, a symmetric,
// diagonally dominant matrix with the MPS Laplacian's weights, the source term of the relaxed
// Koshizuka-Oka form, and p = 0 rows (at the scale of the diagonal) for the 32 surface particles.
TEST(poissonSystem, blockWithSurfaceRing)
{
    const double l0 = 0.01, rho = 1000.0, dt = 1e-3;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(9, 9, l0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int ix = static_cast<int>(i % 9), iy = static_cast<int>(i / 9);
        p.freeSurface[i] = (ix == 0 || iy == 0 || ix == 8 || iy == 8);
        p.numberDensity[i] = disc.numberDensity.n0 * (1.0 + 0.001 * ix);
    }
    pressure::sourceSettings s;
    s.relaxation = 0.2;
    s.compressibility = 1e-9;
    const auto a = assembleOn(p, disc, s, rho, dt);
    ASSERT_EQ(a.system.size(), 81u);
    EXPECT_EQ(a.system.unknowns(), 49u);
    EXPECT_EQ(a.system.referencedClusters, 0u);

    const double c = disc.laplacianCoefficient();
    const double alpha = s.compressibility * rho / (dt * dt);
    for (std::size_t r = 0; r < a.system.size(); ++r)
    {
        const std::size_t i = a.system.particleOf[r];
        EXPECT_EQ(a.system.rowOf[i], static_cast<int>(r));
        EXPECT_EQ(a.system.rowIds[r], p.id[i]);
        EXPECT_EQ(a.system.dirichlet[r], p.freeSurface[i]);
        // Rows sorted, diagonal present.
        for (auto k = a.system.rowOffsets[r] + 1; k < a.system.rowOffsets[r + 1]; ++k)
            EXPECT_LT(a.system.columns[k - 1], a.system.columns[k]);
        ASSERT_TRUE(a.entries.count({static_cast<int>(r), static_cast<int>(r)}));
        // Diagonal = c sum_j w_ij over every pressure-carrying neighbour + alpha rho/dt^2.
        double sumW = 0.0, offDiagonal = 0.0;
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            if (j != i) sumW += kernel::weight((p.position[j] - p.position[i]).norm(), disc.reLaplacian);
        }
        for (const auto& [key, value] : a.entries)
        {
            if (key.first == static_cast<int>(r) && key.second != key.first)
            {
                offDiagonal += value;
                EXPECT_LT(value, 0.0);
                EXPECT_FALSE(a.system.dirichlet[r] || a.system.dirichlet[key.second]) << "a p = 0 row is coupled";
                EXPECT_DOUBLE_EQ(value, a.entries.at({key.second, key.first})) << "not symmetric";
                const std::size_t j = a.system.particleOf[key.second];
                EXPECT_NEAR(value, -c * kernel::weight((p.position[j] - p.position[i]).norm(), disc.reLaplacian),
                            1e-9 * c);
            }
        }
        EXPECT_NEAR(a.entries.at({static_cast<int>(r), static_cast<int>(r)}), c * sumW + alpha, 1e-9 * c * sumW);
        EXPECT_GE(a.entries.at({static_cast<int>(r), static_cast<int>(r)}) + offDiagonal, alpha * (1 - 1e-12));
        const double expectedRhs =
            a.system.dirichlet[r] ? 0.0
                                  : s.relaxation * rho / (dt * dt) * (p.numberDensity[i] / disc.numberDensity.n0 - 1.0);
        EXPECT_NEAR(a.system.rhs[r], expectedRhs, 1e-9 * std::abs(expectedRhs));
    }
}

namespace
{

//- A 7 x 7 block with a free-surface rim, n* and <div u*> varying from particle to particle, and
//  the rhs that assemble() gives it under a velocity-divergence source; expected(e, div) is the
//  source of a particle with number-density error e and divergence div
template <class Expected> void checkDivergenceSource(const pressure::sourceSettings& s, Expected expected)
{
    const double l0 = 0.01, rho = 1000.0, dt = 1e-3;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(7, 7, l0);
    std::vector<double> divergence(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.freeSurface[i] = i % 7 == 0 || i % 7 == 6 || i / 7 == 0 || i / 7 == 6;
        p.numberDensity[i] = disc.numberDensity.n0 * (1.0 - 0.01 + 0.004 * (i % 5));
        divergence[i] = -0.3 + 0.013 * static_cast<double>(i);
    }
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    const auto system = pressure::assemble(p, list, disc, s, rho, dt, &divergence);
    ASSERT_EQ(system.unknowns(), 25u);
    for (std::size_t r = 0; r < system.size(); ++r)
    {
        if (system.dirichlet[r]) continue;
        const std::size_t i = system.particleOf[r];
        const double want = expected(p.numberDensity[i] / disc.numberDensity.n0 - 1.0, divergence[i], rho, dt);
        EXPECT_NEAR(system.rhs[r], want, 1e-9 * std::abs(want) + 1e-9);
    }
    EXPECT_THROW(pressure::assemble(p, list, disc, s, rho, dt), std::logic_error) << "no divergence given";
}

} // namespace

// The mixed source (Tanaka & Masunaga 2010): -(1 - g) rho/dt <div u*> + g rho/dt^2 (n* - n0)/n0.
TEST(poissonSystem, mixedSource)
{
    pressure::sourceSettings s;
    s.type = pressure::sourceSettings::sourceType::mixed;
    s.mixedWeight = 0.05;
    checkDivergenceSource(s, [](double e, double div, double rho, double dt)
                          { return -(1.0 - 0.05) * rho / dt * div + 0.05 * rho / (dt * dt) * e; });
}

// The higher-order source with error compensation (Khayyer & Gotoh 2009, 2011):
// -(1 + |e|) rho/dt div + |dt div| rho/dt^2 e, e = (n* - n0)/n0.
TEST(poissonSystem, higherOrderSource)
{
    pressure::sourceSettings s;
    s.type = pressure::sourceSettings::sourceType::higherOrder;
    checkDivergenceSource(s, [](double e, double div, double rho, double dt)
                          { return -(1.0 + std::abs(e)) * rho / dt * div + std::abs(dt * div) * rho / (dt * dt) * e; });
}

// Dummy particles carry no unknown and add nothing to the matrix; an island with no surface
// particle gets one reference particle (the one of least number density) so that A stays regular.
TEST(poissonSystem, dummiesAndUngroundedIsland)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(6, 6, l0);
    for (std::size_t i = 0; i < 6; ++i) p.type[i] = particleType::dummy; // bottom row
    for (std::size_t i = 0; i < p.size(); ++i) p.numberDensity[i] = disc.numberDensity.n0;
    p.numberDensity[20] = 0.9 * disc.numberDensity.n0;
    const auto a = assembleOn(p, disc, pressure::sourceSettings{}, 1000.0, 1e-3);
    EXPECT_EQ(a.system.referencedClusters, 1u);
    EXPECT_EQ(a.system.size(), 36u - 6u);
    EXPECT_EQ(a.system.unknowns(), 36u - 6u - 1u);
    EXPECT_TRUE(a.system.dirichlet[a.system.rowOf[20]]) << "the reference particle is the one of least n";
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(a.system.rowOf[i], -1);
    // Coincident particles (r = 0) must not leave a hole in a row.
    p.append(p.position[14], particleType::fluid, 100, 0);
    const auto b = assembleOn(p, disc, pressure::sourceSettings{}, 1000.0, 1e-3);
    for (std::size_t r = 0; r < b.system.size(); ++r)
    {
        for (auto k = b.system.rowOffsets[r] + 1; k < b.system.rowOffsets[r + 1]; ++k)
            EXPECT_LT(b.system.columns[k - 1], b.system.columns[k]) << "row " << r;
    }
}

// Several islands of water, some touching the surface and some not: the same system, reference
// particles included, on any thread count (threads join the pairs of their own block, then the
// pairs across blocks).
TEST(poissonSystem, islandsGiveTheSameSystemOnEveryThreadCount)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p;
    for (int island = 0; island < 6; ++island)
    {
        const particles block = test::squareLattice(5, 4, l0);
        for (std::size_t k = 0; k < block.size(); ++k)
        {
            vector x = block.position[k];
            x.x() += island * 0.09; // 4 l0 of gap: no coupling between islands
            p.append(x, particleType::fluid, static_cast<std::int64_t>(p.size()), 0);
        }
    }
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.numberDensity[i] = disc.numberDensity.n0 * (1.0 + 0.01 * std::sin(0.7 * static_cast<double>(i)));
        const bool topRow = (i % 20) >= 15;
        p.freeSurface[i] = topRow && (i / 20) % 2 == 0; // islands 0, 2, 4 touch the surface
    }
    const int threads = threadCount();
    setThreadCount(1);
    const auto serial = assembleOn(p, disc, pressure::sourceSettings{}, 1000.0, 1e-3);
    EXPECT_EQ(serial.system.referencedClusters, 3u);
    for (int t : {2, 3, 4})
    {
        setThreadCount(t);
        const auto threaded = assembleOn(p, disc, pressure::sourceSettings{}, 1000.0, 1e-3);
        EXPECT_EQ(threaded.system.referencedClusters, serial.system.referencedClusters) << t << " threads";
        EXPECT_EQ(threaded.system.dirichlet, serial.system.dirichlet) << t << " threads";
        EXPECT_EQ(threaded.entries, serial.entries) << t << " threads";
        EXPECT_EQ(threaded.system.rhs, serial.system.rhs) << t << " threads";
    }
    setThreadCount(threads);
}
