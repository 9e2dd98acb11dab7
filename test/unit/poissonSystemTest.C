// Assembly of the pressure Poisson equation on small known layouts.
#include "core/parallel.H"
#include "inputErrorOf.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/standard/standard.H"
#include "operators/operators.H"
#include "pressure/poissonSystem.H"
#include "pressure/source/higherOrder/higherOrder.H"
#include "pressure/source/mixed/mixed.H"
#include "pressure/source/numberDensity/numberDensity.H"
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

//- The models of the default case
const dictionary noEntries = dictionary::parse("", "system/mpsSchemes");

//- Assembled with the standard Laplacian and the number-density source of relaxation gamma
assembled assembleOn(const particles& p, const kernel::discretisation& disc, double rho, double dt, double gamma = 0.2,
                     double compressibility = 0.45e-9)
{
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    const laplacianModels::standard laplacian(noEntries, disc);
    const ppeSources::numberDensity source(
        dictionary::parse("relaxation: " + dictionary::text(gamma) + "\n", "pressurePoisson"), disc);
    assembled a{pressure::assemble(p, list, laplacian, source, compressibility, rho, dt), {}};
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
    const double relaxation = 0.2, compressibility = 1e-9;
    const auto a = assembleOn(p, disc, rho, dt, relaxation, compressibility);
    ASSERT_EQ(a.system.size(), 81u);
    EXPECT_EQ(a.system.unknowns(), 49u);
    EXPECT_EQ(a.system.referencedClusters, 0u);

    const double c = laplacianModels::standard(noEntries, disc).coefficient();
    EXPECT_DOUBLE_EQ(c, 2.0 * nDim / (disc.laplacian.lambda * disc.laplacian.n0));
    const double alpha = compressibility * rho / (dt * dt);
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
                                  : relaxation * rho / (dt * dt) * (p.numberDensity[i] / disc.numberDensity.n0 - 1.0);
        EXPECT_NEAR(a.system.rhs[r], expectedRhs, 1e-9 * std::abs(expectedRhs));
    }
}

namespace
{

//- A 7 x 7 block with a free-surface rim, n* and u* varying from particle to particle, and the rhs
//  that assemble() gives it under a velocity-divergence source; expected(e, div, rho, dt) is the
//  source of a particle with number-density error e and the divergence div that
//  divergenceOf(p, list) computes
template <class Source, class Divergence, class Expected>
void checkDivergenceSource(const std::string& entries, Divergence divergenceOf, Expected expected)
{
    const double l0 = 0.01, rho = 1000.0, dt = 1e-3;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(7, 7, l0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.freeSurface[i] = i % 7 == 0 || i % 7 == 6 || i / 7 == 0 || i / 7 == 6;
        p.numberDensity[i] = disc.numberDensity.n0 * (1.0 - 0.01 + 0.004 * (i % 5));
        const vector& x = p.position[i];
        p.velocity[i] = vector(0.3 * std::sin(50.0 * x.y()) - 2.0 * x.x(), 0.1 + 4.0 * x.x() * x.y());
    }
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    Source source(dictionary::parse(entries, "pressurePoisson"), disc);
    source.prepare(p, list);
    const std::vector<double> divergence = divergenceOf(p, list, disc);
    const auto system =
        pressure::assemble(p, list, laplacianModels::standard(noEntries, disc), source, 0.45e-9, rho, dt);
    ASSERT_EQ(system.unknowns(), 25u);
    for (std::size_t r = 0; r < system.size(); ++r)
    {
        if (system.dirichlet[r]) continue;
        const std::size_t i = system.particleOf[r];
        const double want = expected(p.numberDensity[i] / disc.numberDensity.n0 - 1.0, divergence[i], rho, dt);
        EXPECT_GT(std::abs(divergence[i]), 0.1) << "particle " << i;
        EXPECT_NEAR(system.rhs[r], want, 1e-9 * std::abs(want) + 1e-9);
    }
}

//- The MPS divergence of u* over the gradient radius, as the mixed source computes it by default
std::vector<double> mpsDivergence(const particles& p, const neighbourList& list, const kernel::discretisation& disc)
{
    std::vector<double> div;
    operators::divergence(p, list, p.velocity, disc.reGradient, disc.gradient.n0, div);
    return div;
}

//- The mixed source with g = 0.05 of a particle with number-density error e and divergence div
double mixedSourceOfWeight005(double e, double div, double rho, double dt)
{
    return -(1.0 - 0.05) * rho / dt * div + 0.05 * rho / (dt * dt) * e;
}

} // namespace

// The mixed source (Tanaka & Masunaga 2010): -(1 - g) rho/dt <div u*> + g rho/dt^2 (n* - n0)/n0,
// <div u*> the MPS divergence of the gradient radius.
TEST(poissonSystem, mixedSource)
{
    checkDivergenceSource<ppeSources::mixed>("source: mixed\nmixedWeight: 0.05\n", mpsDivergence,
                                             mixedSourceOfWeight005);
}

// With mixedTimeScale tau the weight is g = dt / tau (here 1e-3 / 0.02 = 0.05): the fraction of the
// number-density error corrected a second does not depend on the step.
TEST(poissonSystem, mixedSourceTimeScale)
{
    checkDivergenceSource<ppeSources::mixed>("source: mixed\nmixedTimeScale: 0.02\n", mpsDivergence,
                                             mixedSourceOfWeight005);
    const kernel::discretisation disc(0.01, 2.1, 2.1, 3.1);
    const ppeSources::mixed source(dictionary::parse("source: mixed\nmixedTimeScale: 0.1\n", "pressurePoisson"), disc);
    EXPECT_DOUBLE_EQ(source.weight(1e-3), 0.01);
    EXPECT_DOUBLE_EQ(source.weight(2.5e-4), 0.0025);
    EXPECT_DOUBLE_EQ(source.weight(0.5), 1.0);
    const std::string both = test::inputErrorOf(
        [&]
        {
            ppeSources::mixed(
                dictionary::parse("source: mixed\nmixedWeight: 0.01\nmixedTimeScale: 0.1\n", "pressurePoisson"), disc);
        });
    EXPECT_NE(both.find("give either mixedWeight or mixedTimeScale"), std::string::npos) << both;
    const std::string negative = test::inputErrorOf(
        [&] { ppeSources::mixed(dictionary::parse("source: mixed\nmixedTimeScale: -1\n", "pressurePoisson"), disc); });
    EXPECT_NE(negative.find("expected a time > 0"), std::string::npos) << negative;
}

// With volumeTimeScale tau_V every interior particle's source gets g_V rho/dt^2 times the mean
// number-density error of the interior fluid particles (g_V = dt / tau_V): the same at each, whatever
// its own error; the free-surface particles' errors are left out of the mean.
TEST(poissonSystem, mixedSourceVolumeTimeScale)
{
    const double l0 = 0.01, rho = 1000.0, dt = 1e-3;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(7, 7, l0);
    double sum = 0.0;
    int interior = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.freeSurface[i] = i % 7 == 0 || i % 7 == 6 || i / 7 == 0 || i / 7 == 6;
        p.numberDensity[i] = disc.numberDensity.n0 * (p.freeSurface[i] ? 0.8 : 1.0 + 0.002 * (i % 5));
        if (!p.freeSurface[i])
        {
            sum += p.numberDensity[i] / disc.numberDensity.n0 - 1.0;
            ++interior;
        }
    }
    const double mean = sum / interior;
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    ppeSources::mixed local(dictionary::parse("source: mixed\nmixedTimeScale: 1\n", "pressurePoisson"), disc);
    ppeSources::mixed volume(
        dictionary::parse("source: mixed\nmixedTimeScale: 1\nvolumeTimeScale: 0.1\n", "pressurePoisson"), disc);
    local.prepare(p, list);
    volume.prepare(p, list);
    EXPECT_TRUE(local.distributed());
    EXPECT_FALSE(volume.distributed()) << "the mean is over the whole water: serial only";
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.freeSurface[i]) continue;
        const double added = volume.value(p, i, rho, dt) - local.value(p, i, rho, dt);
        EXPECT_NEAR(added, 0.01 * rho / (dt * dt) * mean, 1e-9 * rho / (dt * dt)) << "particle " << i;
    }
    const std::string negative = test::inputErrorOf(
        [&] { ppeSources::mixed(dictionary::parse("source: mixed\nvolumeTimeScale: 0\n", "pressurePoisson"), disc); });
    EXPECT_NE(negative.find("keyword 'volumeTimeScale': expected a time > 0"), std::string::npos) << negative;
}

// The higher-order source with error compensation (Khayyer & Gotoh 2009, 2011):
// -(1 + |e|) rho/dt div + |dt div| rho/dt^2 e, e = (n* - n0)/n0, div = -(1/n0) Dn*/Dt.
TEST(poissonSystem, higherOrderSource)
{
    checkDivergenceSource<ppeSources::higherOrder>(
        "source: higherOrder\n",
        [](const particles& p, const neighbourList& list, const kernel::discretisation& disc)
        {
            std::vector<double> div;
            operators::numberDensityRateDivergence(p, list, p.velocity, disc.reNumberDensity, disc.numberDensity.n0,
                                                   div);
            return div;
        },
        [](double e, double div, double rho, double dt)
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
    const auto a = assembleOn(p, disc, 1000.0, 1e-3);
    EXPECT_EQ(a.system.referencedClusters, 1u);
    EXPECT_EQ(a.system.size(), 36u - 6u);
    EXPECT_EQ(a.system.unknowns(), 36u - 6u - 1u);
    EXPECT_TRUE(a.system.dirichlet[a.system.rowOf[20]]) << "the reference particle is the one of least n";
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(a.system.rowOf[i], -1);
    // Coincident particles (r = 0) must not leave a hole in a row.
    p.append(p.position[14], particleType::fluid, 100, 0);
    const auto b = assembleOn(p, disc, 1000.0, 1e-3);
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
    const auto serial = assembleOn(p, disc, 1000.0, 1e-3);
    EXPECT_EQ(serial.system.referencedClusters, 3u);
    for (int t : {2, 3, 4})
    {
        setThreadCount(t);
        const auto threaded = assembleOn(p, disc, 1000.0, 1e-3);
        EXPECT_EQ(threaded.system.referencedClusters, serial.system.referencedClusters) << t << " threads";
        EXPECT_EQ(threaded.system.dirichlet, serial.system.dirichlet) << t << " threads";
        EXPECT_EQ(threaded.entries, serial.entries) << t << " threads";
        EXPECT_EQ(threaded.system.rhs, serial.system.rhs) << t << " threads";
    }
    setThreadCount(threads);
}
