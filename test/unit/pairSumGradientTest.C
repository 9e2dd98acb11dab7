// The pairSum pressure gradient: the pair forces cancel on any arrangement, and on a full lattice
// it is the exact gradient of a linear field (the stencil's residual vanishes there).
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "pressure/gradient/pairSum/pairSum.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace mps;

TEST(pairSumGradient, pairForcesCancelOnADisorderedSet)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(12, 9, l0);
    std::vector<scalar> pressure(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double k = static_cast<double>(i);
        p.position[i] += 0.2 * l0 * vector(std::sin(1.7 * k), std::cos(2.3 * k)); // up to 0.2 l0
        pressure[i] = 1000.0 + 300.0 * std::sin(0.9 * k);
    }
    neighbourList list;
    list.build(p.position, disc.reGradient);
    const pressureGradients::pairSum gradient(dictionary::parse("", "system/mpsSchemes"), disc);
    std::vector<vector> g;
    gradient.apply(p, list, pressure, g);
    vector total = vector::Zero();
    double largest = 0.0;
    for (const vector& gi : g)
    {
        total += gi;
        largest = std::max(largest, gi.norm());
    }
    EXPECT_GT(largest, 1e4);
    EXPECT_LT(total.norm(), 1e-9 * largest * double(p.size()));
}

TEST(pairSumGradient, linearFieldOnTheFullLatticeIsExact)
{
    const double l0 = 0.02;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(15, 15, l0);
    const vector slope(3.0, -1.5);
    std::vector<scalar> phi(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 2.0 + slope.dot(p.position[i]);
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    std::vector<vector> g;
    pressureGradients::pairSum(dictionary::parse("", "system/mpsSchemes"), disc).apply(p, list, phi, g);
    const std::size_t centre = 7 * 15 + 7;
    EXPECT_NEAR(g[centre].x(), slope.x(), 1e-9);
    EXPECT_NEAR(g[centre].y(), slope.y(), 1e-9);
}
