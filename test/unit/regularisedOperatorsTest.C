// The corrected pressure gradient and particle shifting: the gradient is exact for a linear field
// on disordered and truncated stencils (the plain form is not), and shifting moves a displaced
// particle back towards its lattice site, leaves the full lattice alone and does not move the
// free surface.
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "operators/operators.H"
#include "pressure/gradient/corrected/corrected.H"
#include "pressure/gradient/plain/plain.H"
#include "regularisation/collision/collision.H"
#include "regularisation/shifting/shifting.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>

using namespace mps;

namespace
{

const dictionary noEntries = dictionary::parse("", "system/mpsSchemes");

//- Largest error of the gradient of phi = 2 + slope.x over the particles at least `margin` l0
//  inside the block (margin 0: all of them), and the number of them
template <class Gradient>
std::pair<double, int> linearFieldError(const particles& p, const kernel::discretisation& disc,
                                        const Gradient& gradient, int nx, int ny, double margin)
{
    const vector slope(3.0, -1.5);
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 2.0 + slope.dot(p.position[i]);
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<vector> g;
    gradient.apply(p, list, phi, g);
    double largest = 0.0;
    int counted = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        const int i = int(k) % nx, j = int(k) / nx;
        if (i < margin || j < margin || i > nx - 1 - margin || j > ny - 1 - margin) continue;
        largest = std::max(largest, (g[k] - slope).norm() / slope.norm());
        ++counted;
    }
    return {largest, counted};
}

} // namespace

TEST(correctedGradient, linearFieldIsExactOnDisorderedStencils)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const pressureGradients::corrected corrected(noEntries, disc);
    const pressureGradients::plain plain(noEntries, disc);
    for (const double amplitude : {0.1, 0.2})
    {
        const particles p = test::disorderedLattice(16, 14, l0, amplitude, 7);
        const auto [error, counted] = linearFieldError(p, disc, corrected, 16, 14, 3);
        EXPECT_GT(counted, 50);
        EXPECT_LT(error, 1e-10) << "perturbation " << amplitude << " l0";
        // The uncorrected form is not: the same stencils leave several per cent.
        EXPECT_GT(linearFieldError(p, disc, plain, 16, 14, 3).first, 0.02) << "perturbation " << amplitude << " l0";
    }
}

TEST(correctedGradient, linearFieldIsExactOnTruncatedStencils)
{
    // Every particle of the block, its edges and corners included (half and quarter stencils).
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::disorderedLattice(12, 10, l0, 0.15, 3);
    const auto [error, counted] = linearFieldError(p, disc, pressureGradients::corrected(noEntries, disc), 12, 10, 0);
    EXPECT_EQ(counted, 120);
    EXPECT_LT(error, 1e-10);
    // The plain form is off by about half the gradient at the edges.
    EXPECT_GT(linearFieldError(p, disc, pressureGradients::plain(noEntries, disc), 12, 10, 0).first, 0.3);
}

TEST(correctedGradient, isThePlainGradientOnTheFullLattice)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::squareLattice(13, 13, l0);
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) phi[i] = std::sin(40.0 * p.position[i].x()) * p.position[i].y();
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<vector> a, b;
    pressureGradients::corrected(noEntries, disc).apply(p, list, phi, a);
    pressureGradients::plain(noEntries, disc).apply(p, list, phi, b);
    const std::size_t centre = 6 * 13 + 6;
    EXPECT_NEAR((a[centre] - b[centre]).norm(), 0.0, 1e-9 * b[centre].norm());
}

TEST(correctedGradient, aLineOfParticlesFallsBackToThePlainForm)
{
    // A one-dimensional stencil has a singular moment matrix.
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::squareLattice(9, 1, l0);
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 5.0 * p.position[i].x();
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<vector> a, b;
    pressureGradients::corrected(noEntries, disc).apply(p, list, phi, a);
    pressureGradients::plain(noEntries, disc).apply(p, list, phi, b);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        ASSERT_TRUE(a[i].allFinite());
        EXPECT_NEAR((a[i] - b[i]).norm(), 0.0, 1e-12);
    }
}

TEST(shifting, movesADisplacedParticleBackAndLeavesTheLatticeAlone)
{
    const double l0 = 0.01;
    particles p = test::squareLattice(13, 13, l0);
    p.freeSurface.assign(p.size(), 0);
    p.freeSurface[0] = 1; // a surface far from the particles looked at
    for (vector& u : p.velocity) u = vector(0.1, 0.0);
    const std::size_t centre = 6 * 13 + 6, neighbour = 6 * 13 + 9;
    const vector site = p.position[centre];
    p.position[centre] += vector(0.15 * l0, -0.1 * l0);
    const vector latticeSite = p.position[neighbour];
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    const regularisations::shifting model(noEntries, l0);
    const double before = (p.position[centre] - site).norm();
    model.apply(p, list, 1e-3, true);
    const double after = (p.position[centre] - site).norm();
    EXPECT_LT(after, before);
    EXPECT_GT(after, 0.5 * before); // a small step towards the site, not a jump
    // Three spacings away the stencil is the full lattice's: no shift.
    EXPECT_NEAR((p.position[neighbour] - latticeSite).norm(), 0.0, 1e-15);
}

TEST(shifting, doesNotMoveTheFreeSurfaceOrTheParticlesAtRest)
{
    const double l0 = 0.01;
    particles p = test::disorderedLattice(10, 8, l0, 0.2, 11);
    p.freeSurface.assign(p.size(), 0);
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        p.velocity[k] = vector(0.2, 0.0);
        if (k / 10 == 7) p.freeSurface[k] = 1; // the top row
    }
    p.velocity[0] = vector::Zero();
    const std::vector<vector> before = p.position;
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    regularisations::shifting(noEntries, l0).apply(p, list, 1e-3, true);
    int moved = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        const bool fixed = k / 10 >= 6 || k == 0; // the surface, the row under it, the particle at rest
        if (fixed)
        {
            EXPECT_EQ(p.position[k], before[k]) << "particle " << k;
        }
        else if (p.position[k] != before[k])
        {
            ++moved;
        }
    }
    EXPECT_GT(moved, 50);
}

TEST(correctedDivergence, linearFieldIsExactOnDisorderedAndTruncatedStencils)
{
    // u = A x + b with div u = trace A = 1.5, at every particle of a disordered block (edges and
    // corners included); the MPS divergence is off at the edges by about half.
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    const particles p = test::disorderedLattice(12, 10, l0, 0.15, 5);
    Eigen::Matrix2d A;
    A << 2.0, 0.7, -0.4, -0.5;
    std::vector<vector> u(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) u[i] = A * p.position[i] + vector(0.3, -0.1);
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<scalar> corrected, standard;
    operators::correctedDivergence(p, list, u, disc.reGradient, disc.gradient.n0, 0.1, corrected);
    operators::divergence(p, list, u, disc.reGradient, disc.gradient.n0, standard);
    double largest = 0.0, largestStandard = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        largest = std::max(largest, std::abs(corrected[i] - 1.5));
        largestStandard = std::max(largestStandard, std::abs(standard[i] - 1.5));
    }
    EXPECT_LT(largest, 1e-10);
    EXPECT_GT(largestStandard, 0.3);
}

TEST(collision, reportsTheKineticEnergyItTakesOut)
{
    // A head-on pair closer than the collision distance, at +v and -v: after it each goes back at
    // e v, so (1 - e^2) v^2 of the pair's v^2 (per unit mass of a particle) is taken out.
    const double l0 = 0.01, v = 0.7, e = 0.2;
    particles p;
    p.append(vector(0.0, 0.0), particleType::fluid, 0, 0);
    p.append(vector(0.4 * l0, 0.0), particleType::fluid, 1, 0);
    p.velocity[0] = vector(v, 0.0);
    p.velocity[1] = vector(-v, 0.0);
    neighbourList list;
    list.build(p.position, l0);
    const auto result = regularisations::collision(0.5 * l0, e).apply(p, list, 1e-3, true);
    EXPECT_EQ(result.particles, 2u);
    EXPECT_NEAR(p.velocity[0].x(), -e * v, 1e-14);
    EXPECT_NEAR(result.kineticEnergyChange, -(1.0 - e * e) * v * v, 1e-14);
}

TEST(shifting, movesNothingBeforeTheFirstPressureStep)
{
    // No particle is flagged free surface before the first pressure step; a shift then would pull
    // the surface particles out of the water.
    const double l0 = 0.01;
    particles p = test::disorderedLattice(10, 8, l0, 0.2, 13);
    p.freeSurface.assign(p.size(), 0);
    for (vector& u : p.velocity) u = vector(0.2, 0.0);
    const std::vector<vector> before = p.position;
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    EXPECT_EQ(regularisations::shifting(noEntries, l0).apply(p, list, 1e-3, true).particles, 0u);
    EXPECT_EQ(p.position, before);
}

TEST(shifting, constantDiffusionMovesADisplacedParticleAtRestBack)
{
    // D = A l0^2 a step: still water is kept ordered too (Lind's D = A l0 |u| dt leaves it alone).
    const double l0 = 0.01;
    particles p = test::squareLattice(13, 13, l0);
    p.freeSurface.assign(p.size(), 0);
    p.freeSurface[0] = 1;
    const std::size_t centre = 6 * 13 + 6;
    const vector site = p.position[centre];
    p.position[centre] += vector(0.15 * l0, -0.1 * l0);
    const double before = (p.position[centre] - site).norm();
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    const dictionary velocityScaled = dictionary::parse("coefficient: 0.1\n", "system/mpsSchemes");
    particles q = p;
    EXPECT_EQ(regularisations::shifting(velocityScaled, l0).apply(q, list, 1e-3, true).particles, 0u);
    const dictionary constant = dictionary::parse("diffusion: constant\ncoefficient: 0.1\n", "system/mpsSchemes");
    regularisations::shifting(constant, l0).apply(p, list, 1e-3, true);
    const double after = (p.position[centre] - site).norm();
    EXPECT_LT(after, 0.95 * before);
    EXPECT_GT(after, 0.3 * before);
}

namespace
{

//- The top row of a lattice flagged free surface, its middle particle moved along it by 0.2 l0;
//  returns the positions after one shift of the given surface treatment
std::vector<vector> shiftedSurfaceRow(const std::string& surface, std::size_t& moved, vector& site)
{
    const double l0 = 0.01;
    const int nx = 15, ny = 8;
    particles p = test::squareLattice(nx, ny, l0);
    p.freeSurface.assign(p.size(), 0);
    for (std::size_t k = 0; k < p.size(); ++k)
        if (int(k) / nx == ny - 1) p.freeSurface[k] = 1;
    moved = (ny - 1) * nx + nx / 2;
    site = p.position[moved];
    p.position[moved].x() += 0.2 * l0;
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    const dictionary dict =
        dictionary::parse("diffusion: constant\ncoefficient: 0.2\nsurface: " + surface + "\n", "system/mpsSchemes");
    regularisations::shifting(dict, l0).apply(p, list, 1e-3, true);
    return p.position;
}

} // namespace

TEST(shifting, atTheSurfaceMovesAlongItAndNeverOut)
{
    const double l0 = 0.01;
    const double top = 7 * l0;
    for (const std::string surface : {"tangential", "inward"})
    {
        std::size_t moved = 0;
        vector site;
        const std::vector<vector> x = shiftedSurfaceRow(surface, moved, site);
        // Back towards its site along the surface ...
        EXPECT_LT(std::abs(x[moved].x() - site.x()), 0.19 * l0) << surface;
        // ... and no surface particle lifted out of the water. Unshifted, the truncated stencil
        // of the top row would push each of them up by 0.098 l0; what is left is the tangent of
        // a normal tilted by the displaced particle (at most 0.0045 l0 here).
        for (std::size_t k = 7 * 15; k < 8 * 15; ++k) EXPECT_LT(x[k].y() - top, 0.01 * l0) << surface << " " << k;
    }
}

TEST(shifting, theSurfaceOptionIsChecked)
{
    const dictionary dict = dictionary::parse("surface: outward\n", "system/mpsSchemes");
    EXPECT_THROW(regularisations::shifting(dict, 0.01), std::exception);
}

TEST(shifting, inwardKeepsTheShiftIntoTheWater)
{
    // A surface particle with another one 0.3 l0 above it: 'inward' moves it down, into the water,
    // 'tangential' only along the surface (and lets the pair clump).
    const double l0 = 0.01;
    const int nx = 15, ny = 8;
    std::map<std::string, double> drop;
    for (const std::string surface : {"tangential", "inward"})
    {
        particles p = test::squareLattice(nx, ny, l0);
        const std::size_t below = (ny - 1) * nx + nx / 2;
        p.append(p.position[below] + vector(0.0, 0.3 * l0), particleType::fluid, 1000, 0);
        p.freeSurface.assign(p.size(), 0);
        for (std::size_t k = (ny - 1) * nx; k < p.size(); ++k) p.freeSurface[k] = 1;
        const double y = p.position[below].y();
        neighbourList list;
        list.build(p.position, 2.1 * l0);
        const dictionary dict =
            dictionary::parse("diffusion: constant\ncoefficient: 0.2\nsurface: " + surface + "\n", "system/mpsSchemes");
        regularisations::shifting(dict, l0).apply(p, list, 1e-3, true);
        drop[surface] = y - p.position[below].y();
    }
    EXPECT_GT(drop["inward"], 0.05 * l0);
    EXPECT_LT(std::abs(drop["tangential"]), 0.01 * l0);
}

TEST(shifting, aCollisionEntryCollidesFirstThenShifts)
{
    // In the bulk of a lattice (a surface flagged far away), a head-on pair at 0.4 l0: the
    // collisions of the `collision` entry turn it round and report what they take out; the shift
    // then moves the pair apart.
    const double l0 = 0.01, v = 0.7, e = 0.2;
    particles p = test::squareLattice(13, 13, l0);
    p.freeSurface.assign(p.size(), 0);
    p.freeSurface[0] = 1;
    const std::size_t a = 6 * 13 + 6, b = 6 * 13 + 7;
    p.position[a].x() += 0.3 * l0;
    p.position[b].x() -= 0.3 * l0;
    p.velocity[a] = vector(v, 0.0);
    p.velocity[b] = vector(-v, 0.0);
    const double gap = (p.position[b] - p.position[a]).norm();
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    const dictionary dict = dictionary::parse(
        "diffusion: constant\ncoefficient: 0.1\ncollision: {distance: 0.5, restitution: 0.2}\n", "system/mpsSchemes");
    const regularisations::shifting model(dict, l0);
    const auto result = model.apply(p, list, 1e-3, false);
    EXPECT_NEAR(p.velocity[a].x(), -e * v, 1e-14);
    EXPECT_NEAR(result.kineticEnergyChange, -(1.0 - e * e) * v * v, 1e-14);
    EXPECT_GT((p.position[b] - p.position[a]).norm(), gap + 0.01 * l0);
    EXPECT_NE(model.description().find("collision"), std::string::npos);
}

TEST(shifting, aDropOfSurfaceParticlesIsPushedApart)
{
    // A drop of three surface particles, a pair 0.4 l0 apart and a third in range of the upper
    // one only: the gradients of the pair's lower particle and its neighbours agree on no normal
    // (their sum is the third's small pull, under half a flat surface's, and not zero), so its
    // shift is the bulk's and parts the pair; a normal taken from that sum lies near the pair's
    // axis and would cancel most of it.
    const double l0 = 0.01;
    for (const std::string surface : {"tangential", "inward"})
    {
        particles p;
        p.append(vector(0.0, 0.0), particleType::fluid, 0, 0);
        p.append(vector(0.1 * l0, 0.39 * l0), particleType::fluid, 1, 0);
        p.append(vector(-0.3 * l0, 2.3 * l0), particleType::fluid, 2, 0);
        p.freeSurface.assign(p.size(), 1);
        const vector axis = (p.position[1] - p.position[0]).normalized();
        const vector lower = p.position[0];
        neighbourList list;
        list.build(p.position, 2.1 * l0);
        const dictionary dict =
            dictionary::parse("diffusion: constant\ncoefficient: 0.1\nsurface: " + surface + "\n", "system/mpsSchemes");
        const auto result = regularisations::shifting(dict, l0).apply(p, list, 1e-3, true);
        // The lower one moves away from the upper one by the whole capped shift, 0.1 l0 (about
        // 0.04 l0 with the normal taken out)
        EXPECT_GT(-(p.position[0] - lower).dot(axis), 0.08 * l0) << surface;
        EXPECT_EQ(result.particles, 3u) << surface;
    }
}

TEST(shifting, reportsTheSumOfItsShifts)
{
    // The energy ledger's displacement is the sum of what the positions moved.
    const double l0 = 0.01;
    particles p = test::disorderedLattice(10, 8, l0, 0.2, 17);
    p.freeSurface.assign(p.size(), 0);
    for (std::size_t k = 70; k < 80; ++k) p.freeSurface[k] = 1;
    const std::vector<vector> before = p.position;
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    const dictionary dict =
        dictionary::parse("diffusion: constant\ncoefficient: 0.1\nsurface: inward\n", "system/mpsSchemes");
    const auto result = regularisations::shifting(dict, l0).apply(p, list, 1e-3, true);
    vector moved = vector::Zero();
    for (std::size_t k = 0; k < p.size(); ++k) moved += p.position[k] - before[k];
    EXPECT_GT(result.displacement.norm(), 0.01 * l0);
    EXPECT_NEAR((result.displacement - moved).norm(), 0.0, 1e-12 * l0);
}

TEST(collision, reportsTheDisplacementOfItsVelocityChangeOnEitherConfiguration)
{
    // A particle hitting a fixed wall particle: its velocity change dv moves it by dt dv within
    // the step, on r* at once, on r^n with u^{n+1}; the ledger counts dt dv either way.
    const double l0 = 0.01, v = 0.5, e = 0.2, dt = 1e-3;
    for (const bool predicted : {true, false})
    {
        particles p;
        p.append(vector(0.0, 0.0), particleType::fluid, 0, 0);
        p.append(vector(0.0, -0.4 * l0), particleType::wall, 1, 0);
        p.velocity[0] = vector(0.0, -v);
        neighbourList list;
        list.build(p.position, l0);
        const auto result = regularisations::collision(0.5 * l0, e).apply(p, list, dt, predicted);
        EXPECT_NEAR(result.displacement.y(), dt * (1.0 + e) * v, 1e-15) << predicted;
    }
}

TEST(shifting, movesNothingNextToAMovingWall)
{
    // A displaced fluid particle one spacing from a wall column: shifted while the wall is at
    // rest, left alone while the wall moves (a paddle's stroke is not to be added to).
    const double l0 = 0.01;
    for (const bool moving : {false, true})
    {
        particles p = test::squareLattice(9, 9, l0);
        for (std::size_t k = 0; k < p.size(); ++k)
            if (k % 9 == 0)
            {
                p.type[k] = particleType::wall;
                if (moving) p.velocity[k] = vector(0.1, 0.0);
            }
        p.freeSurface.assign(p.size(), 0);
        p.freeSurface[8] = 1;
        const std::size_t next = 4 * 9 + 1;
        p.position[next] += vector(0.0, 0.2 * l0);
        const vector before = p.position[next];
        neighbourList list;
        list.build(p.position, 2.1 * l0);
        const dictionary dict = dictionary::parse("diffusion: constant\ncoefficient: 0.1\n", "system/mpsSchemes");
        regularisations::shifting(dict, l0).apply(p, list, 1e-3, true);
        if (moving)
            EXPECT_EQ(p.position[next], before);
        else
            EXPECT_GT((p.position[next] - before).norm(), 0.01 * l0);
    }
}

// correctVelocity: in a linear flow u = (a + b y, c x) on a disordered block, every shifted
// particle leaves with the flow's velocity at its new position (the corrected gradient is exact for
// a linear field), and the kinetic energy the model reports is the change it made. Without the entry
// the velocities are left as they were.
TEST(shifting, correctVelocityGivesTheLinearFlowAtTheShiftedPosition)
{
    const double l0 = 0.01;
    particles p = test::disorderedLattice(14, 14, l0, 0.15, 5);
    p.freeSurface.assign(p.size(), 0);
    p.freeSurface[0] = 1;
    const auto flow = [](const vector& x) { return vector(0.1 + 3.0 * x.y(), -2.0 * x.x()); };
    for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = flow(p.position[i]);
    neighbourList list;
    list.build(p.position, 2.1 * l0);
    const dictionary entries =
        dictionary::parse("diffusion: constant\ncoefficient: 0.1\ncorrectVelocity: true\n", "system/mpsSchemes");
    particles q = p;
    const auto result = regularisations::shifting(entries, l0).apply(p, list, 1e-3, false);
    ASSERT_GT(result.particles, 20u);
    std::size_t moved = 0;
    scalar kinetic = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        kinetic += 0.5 * (p.velocity[i].squaredNorm() - q.velocity[i].squaredNorm());
        if (p.position[i] == q.position[i]) continue;
        ++moved;
        EXPECT_NEAR((p.velocity[i] - flow(p.position[i])).norm(), 0.0, 1e-12) << "particle " << i;
    }
    EXPECT_EQ(moved, result.particles);
    EXPECT_NEAR(result.kineticEnergyChange, kinetic, 1e-15);
    const std::vector<vector> before = q.velocity;
    const dictionary plain = dictionary::parse("diffusion: constant\ncoefficient: 0.1\n", "system/mpsSchemes");
    EXPECT_GT(regularisations::shifting(plain, l0).apply(q, list, 1e-3, false).particles, 20u);
    EXPECT_EQ(q.velocity, before);
}
