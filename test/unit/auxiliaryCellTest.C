// The auxiliary-cell criteria on static particle sets (method.md section 3).
#include "freeSurface/auxiliaryCell24/auxiliaryCell24.H"
#include "freeSurface/auxiliaryCell8/auxiliaryCell8.H"
#include "io/dictionary.H"
#include "kernel/weight.H"
#include "neighbour/neighbourList.H"
#include "operators/operators.H"
#include "testLattice.H"

#include <gtest/gtest.h>

using namespace mps;

namespace
{

constexpr double l0 = 0.01;

struct flagged
{
    std::vector<std::uint8_t> layer, spray;
};

flagged classify(particles& p)
{
    const dictionary dict = dictionary::parse("beta: 0.97\ncellSize: 1.0\n", "freeSurface");
    const freeSurface::auxiliaryCell8 layer(dict, l0);
    const freeSurface::auxiliaryCell24 spray(dict, l0);
    neighbourList list;
    list.build(p.position, spray.reach() * (1 + 1e-9));
    operators::numberDensity(p, list, 2.1 * l0, p.numberDensity);
    layer.markFreeSurface(p, kernel::computeLatticeConstants(2.1 * l0, l0).n0, list);
    flagged f;
    layer.markSurfaceLayer(p, list, f.layer);
    spray.markSpray(p, list, f.spray);
    return f;
}

} // namespace

// A block of water 30 x 12 with an isolated particle and a 3-particle cluster above it.
TEST(auxiliaryCell, layerAndSpray)
{
    particles p = test::squareLattice(30, 12, l0);
    const std::size_t bulk = p.size();
    p.append(vector(5 * l0, 15 * l0), particleType::fluid, 1000, 0);  // isolated, 4 l0 above the top row
    p.append(vector(20 * l0, 16 * l0), particleType::fluid, 1001, 0); // cluster of three
    p.append(vector(21 * l0, 16 * l0), particleType::fluid, 1002, 0);
    p.append(vector(20.5 * l0, 16.9 * l0), particleType::fluid, 1003, 0);
    const flagged f = classify(p);

    for (std::size_t i = 0; i < bulk; ++i)
    {
        const int ix = static_cast<int>(i % 30), iy = static_cast<int>(i / 30);
        if (ix < 3 || ix >= 27 || iy < 3) continue; // away from the block's sides and bottom
        EXPECT_EQ(f.layer[i], iy == 11) << "row " << iy << ", column " << ix;
        EXPECT_EQ(f.spray[i], 0) << "bulk surface particle at row " << iy << ", column " << ix;
    }
    for (std::size_t i = bulk; i < p.size(); ++i)
    {
        EXPECT_TRUE(p.freeSurface[i]) << "id " << p.id[i];
        EXPECT_TRUE(f.layer[i]) << "id " << p.id[i];
        EXPECT_TRUE(f.spray[i]) << "id " << p.id[i];
    }
}

// A particle must satisfy delta0 to be in the layer; wall particles never are; a film one particle
// thick on a wall is all layer (its cells above are empty) and its particles are not spray (the
// wall fills the runs of the outer ring below them).
TEST(auxiliaryCell, needsDelta0AndWallsAreNotLayer)
{
    particles p = test::squareLattice(20, 5, l0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (i / 20 < 4) p.type[i] = particleType::wall;
    }
    const flagged f = classify(p);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.freeSurface[i])
        {
            EXPECT_EQ(f.layer[i], 0);
        }
        if (p.type[i] != particleType::fluid)
        {
            EXPECT_EQ(f.layer[i], 0) << "walls are never in the layer";
        }
        const int ix = static_cast<int>(i % 20);
        if (p.type[i] == particleType::fluid && ix > 2 && ix < 17)
        {
            EXPECT_EQ(f.layer[i], 1) << "film, column " << ix;
            EXPECT_EQ(f.spray[i], 0) << "film, column " << ix;
        }
    }
}

TEST(auxiliaryCell, reachCoversTheBlock)
{
    const freeSurface::auxiliaryCells cells(0.02);
    EXPECT_NEAR(cells.reach(1), 1.5 * 0.02 * std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(cells.reach(2), 2.5 * 0.02 * std::sqrt(2.0), 1e-15);
}

// dirichlet: emptyCell. In a block of water, the 8 neighbours of one particle are moved 0.15 l0
// away from it: its number density falls under beta n0 (delta0 flags it), but each of its 8
// auxiliary cells still holds one, so the emptyCell set does not take it; the top row is in both.
TEST(auxiliaryCell, emptyCellDirichletSetSkipsAHoleInTheBulk)
{
    particles p = test::squareLattice(20, 12, l0);
    const std::size_t centre = 6 * 20 + 10;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const vector d = p.position[i] - p.position[centre];
        if (i != centre && d.norm() < 1.5 * l0) p.position[i] += 0.15 * l0 * d.normalized();
    }
    const scalar n0 = kernel::computeLatticeConstants(2.1 * l0, l0).n0;
    neighbourList list;
    list.build(p.position, 3.1 * l0);
    operators::numberDensity(p, list, 2.1 * l0, p.numberDensity);
    ASSERT_LT(p.numberDensity[centre], 0.97 * n0);

    const auto mark = [&](const std::string& dirichlet)
    {
        const auto criterion = freeSurface::freeSurfaceCriterion::New(
            dictionary::parse("type: numberDensity\nbeta: 0.97\ndirichlet: " + dirichlet + "\n", "freeSurface"), l0);
        EXPECT_GE(3.1 * l0, criterion->dirichletReach());
        criterion->markFreeSurface(p, n0, list);
        return p.freeSurface;
    };
    const std::vector<std::uint8_t> delta0 = mark("numberDensity"), emptyCell = mark("emptyCell");
    EXPECT_TRUE(delta0[centre]);
    EXPECT_FALSE(emptyCell[centre]);
    for (std::size_t ix = 3; ix < 17; ++ix)
    {
        EXPECT_TRUE(delta0[11 * 20 + ix]) << "top row, column " << ix;
        EXPECT_TRUE(emptyCell[11 * 20 + ix]) << "top row, column " << ix;
        EXPECT_FALSE(emptyCell[9 * 20 + ix]) << "third row from the top, column " << ix;
    }
}

// release: a particle flagged in the last step stays flagged until n* >= release n0; one that was
// not is flagged under beta n0 only. release under beta is an input error.
TEST(freeSurfaceCriterion, releaseKeepsAFlaggedParticleUntilItsThreshold)
{
    particles p = test::squareLattice(4, 1, l0);
    const scalar n0 = 6.5;
    const auto criterion = freeSurface::freeSurfaceCriterion::New(
        dictionary::parse("type: numberDensity\nbeta: 0.97\nrelease: 0.99\n", "freeSurface"), l0);
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    p.numberDensity = {0.98 * n0, 0.98 * n0, 0.995 * n0, 0.96 * n0};
    p.freeSurface = {1, 0, 1, 0};
    criterion->markFreeSurface(p, n0, list);
    EXPECT_EQ(p.freeSurface, (std::vector<std::uint8_t>{1, 0, 0, 1}));

    const auto noHysteresis = freeSurface::freeSurfaceCriterion::New(
        dictionary::parse("type: numberDensity\nbeta: 0.97\n", "freeSurface"), l0);
    p.freeSurface = {1, 0, 1, 0};
    noHysteresis->markFreeSurface(p, n0, list);
    EXPECT_EQ(p.freeSurface, (std::vector<std::uint8_t>{0, 0, 0, 1}));

    EXPECT_THROW(freeSurface::freeSurfaceCriterion::New(
                     dictionary::parse("type: numberDensity\nbeta: 0.97\nrelease: 0.95\n", "freeSurface"), l0),
                 std::exception);
}
