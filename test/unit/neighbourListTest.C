// Cell-list neighbour search against brute force; the cell ordering is a permutation.
#include "core/parallel.H"
#include "neighbour/neighbourList.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

using namespace mps;

TEST(neighbourList, matchesBruteForce)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 0.7);
    std::vector<vector> x(600);
    for (auto& xi : x) xi = vector(u(rng), 0.5 * u(rng));
    const double radius = 0.061;
    neighbourList list;
    list.build(x, radius);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        std::set<std::int32_t> expected;
        for (std::size_t j = 0; j < x.size(); ++j)
        {
            if (j != i && (x[j] - x[i]).norm() < radius) expected.insert(static_cast<std::int32_t>(j));
        }
        const auto found = list.neighbours(i);
        std::set<std::int32_t> got(found.begin(), found.end());
        EXPECT_EQ(got.size(), found.size()) << "duplicate neighbours of " << i;
        // The list may hold pairs at exactly the radius; it must hold every closer pair.
        for (const auto j : expected) EXPECT_TRUE(got.count(j)) << i << " misses " << j;
        for (const auto j : got) EXPECT_LE((x[j] - x[i]).norm(), radius * (1 + 1e-12));
    }
}

TEST(neighbourList, nearListHoldsThePairsWithinItsRadiusInTheWiderOrder)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<vector> x(500);
    for (auto& xi : x) xi = vector(u(rng), 0.4 * u(rng));
    neighbourList wide, near, direct;
    wide.build(x, 0.09, near, 0.05);
    direct.build(x, 0.05);
    EXPECT_DOUBLE_EQ(near.radius(), 0.05);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        std::vector<std::int32_t> expected;
        for (const std::int32_t j : wide.neighbours(i))
            if ((x[j] - x[i]).norm() < 0.05) expected.push_back(j);
        const auto found = near.neighbours(i);
        EXPECT_EQ(std::vector<std::int32_t>(found.begin(), found.end()), expected) << "particle " << i;
        const auto d = direct.neighbours(i);
        EXPECT_EQ(std::set<std::int32_t>(found.begin(), found.end()), std::set<std::int32_t>(d.begin(), d.end()))
            << "particle " << i;
    }
}

// Built again as the particles move (the list grows and shrinks) and on any thread count, the lists
// are the same arrays: blocks of particles are joined in order.
TEST(neighbourList, isTheSameOnEveryThreadCountAndRebuild)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<vector> x(3000);
    for (auto& xi : x) xi = vector(u(rng), 0.5 * u(rng));
    const int threads = threadCount();
    for (double squeeze : {1.0, 0.8, 1.1})
    {
        for (auto& xi : x) xi.y() *= squeeze; // denser, then sparser: more and fewer pairs
        neighbourList serialWide, serialNear;
        setThreadCount(1);
        serialWide.build(x, 0.05, serialNear, 0.03);
        for (int t : {2, 3})
        {
            setThreadCount(t);
            static neighbourList wide, near; // kept across the loop: rebuilt, not new
            wide.build(x, 0.05, near, 0.03);
            EXPECT_EQ(wide.offsets(), serialWide.offsets()) << t << " threads";
            EXPECT_EQ(wide.indices(), serialWide.indices()) << t << " threads";
            EXPECT_EQ(near.offsets(), serialNear.offsets()) << t << " threads";
            EXPECT_EQ(near.indices(), serialNear.indices()) << t << " threads";
        }
    }
    setThreadCount(threads);
}

TEST(neighbourList, sortByCellIsADeterministicPermutation)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<vector> x(500);
    std::vector<std::int64_t> id(500);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        x[i] = vector(u(rng), u(rng));
        id[i] = static_cast<std::int64_t>(1000 - i);
    }
    const auto order = neighbourList::sortByCell(x, id, 0.1);
    std::vector<std::int32_t> sorted(order);
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::int32_t> identity(x.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(sorted, identity);

    // The same particles in another storage order give the same sequence of ids.
    std::vector<vector> x2(x.rbegin(), x.rend());
    std::vector<std::int64_t> id2(id.rbegin(), id.rend());
    const auto order2 = neighbourList::sortByCell(x2, id2, 0.1);
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(id[order[k]], id2[order2[k]]);
}
