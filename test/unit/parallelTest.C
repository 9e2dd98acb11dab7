// The loop helpers: results that do not depend on the thread count.
#include "core/parallel.H"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace mps;

// The first of the largest keys, as a serial loop finds it, on any thread count; keys of -infinity
// (particles that do not count) are never chosen unless nothing else is there.
TEST(parallel, indexOfLargestIsTheFirstLargestOnEveryThreadCount)
{
    std::vector<double> key(1001);
    for (std::size_t i = 0; i < key.size(); ++i) key[i] = std::floor(10.0 * std::sin(0.37 * double(i)));
    key[123] = -std::numeric_limits<double>::infinity();
    std::size_t serial = 0;
    for (std::size_t i = 1; i < key.size(); ++i)
        if (key[i] > key[serial]) serial = i;
    ASSERT_EQ(key[serial], 9.0);
    const int threads = threadCount();
    for (int t : {1, 2, 3, 4, 7})
    {
        setThreadCount(t);
        EXPECT_EQ(indexOfLargest(key.size(), [&](std::size_t i) { return key[i]; }), serial) << t << " threads";
        EXPECT_EQ(indexOfLargest(key.size(), [&](std::size_t) { return -std::numeric_limits<double>::infinity(); }),
                  key.size())
            << t << " threads";
    }
    setThreadCount(threads);
}
