// The resident-memory figures of the run summary and the benchmark.
#include "core/memoryUsage.H"

#include <gtest/gtest.h>

#include <vector>

using namespace mps;

// Touched heap memory counts as resident and not as file pages; the executable's own code is file
// pages; the peak is not below the present.
TEST(memoryUsage, countsTouchedDataAsResidentAndCodeAsFilePages)
{
    const std::size_t before = residentBytes();
    const std::size_t filesBefore = fileBackedResidentBytes();
    ASSERT_GT(before, 0u);
    EXPECT_GT(filesBefore, 0u);
    EXPECT_LT(filesBefore, before);

    constexpr std::size_t size = 64u << 20;
    std::vector<char> block(size, 1); // written, so every page of it is resident
    const std::size_t after = residentBytes();
    EXPECT_GT(after, before + size * 9 / 10);
    EXPECT_LT(fileBackedResidentBytes(), filesBefore + size / 10);
    // The kernel's peak trails its present count by what it has not yet synced (here 0.2 MiB).
    EXPECT_GE(peakResidentBytes(), after - (1u << 20));
    EXPECT_EQ(block[size - 1], 1);
}
