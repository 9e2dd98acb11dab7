/*---------------------------------------------------------------------------*\
Description
    The loop wrappers that own every particle loop. A kernel is a callable of
    the particle index i; it writes only to data of particle i, so the loop
    can run threaded and the result does not depend on the thread count.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mps
{

template <class Kernel> void forEachParticle(std::size_t n, Kernel&& kernel)
{
    const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < count; ++i)
    {
        kernel(static_cast<std::size_t>(i));
    }
}

//- Threads a loop may use (1 without OpenMP)
inline int threadCount()
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

//- Use this many threads from now on (no effect without OpenMP)
inline void setThreadCount([[maybe_unused]] int threads)
{
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
}

//- [0, n) cut into `blocks` contiguous ranges in order: block b is [first(b), first(b + 1))
struct blockRanges
{
    std::size_t n;
    std::size_t blocks;
    std::size_t first(std::size_t b) const { return n * b / blocks; }
};

//- One block per thread, in order: kernel(b, begin, end) for each block of [0, n), the blocks in
//  parallel. For loops whose output per particle has no fixed place (appended to a buffer of the
//  block, joined in block order after), so that it is the same for any thread count.
template <class Kernel> void forEachBlock(const blockRanges& ranges, Kernel&& kernel)
{
    const long blockCount = static_cast<long>(ranges.blocks);
#pragma omp parallel for schedule(static, 1)
    for (long block = 0; block < blockCount; ++block)
    {
        const auto b = static_cast<std::size_t>(block);
        kernel(b, ranges.first(b), ranges.first(b + 1));
    }
}

//- The blocks forEachBlock gives each thread
inline blockRanges threadBlocks(std::size_t n) { return {n, static_cast<std::size_t>(threadCount())}; }

//- The index of the largest key(i) over [0, n): the first of equal ones, as a serial loop finds
//  it; n when every key is -infinity. Threads take blocks in order and the blocks' winners are
//  compared in block order.
template <class Key> std::size_t indexOfLargest(std::size_t n, Key&& key)
{
    const blockRanges ranges = threadBlocks(n);
    std::vector<double> bestKey(ranges.blocks, -std::numeric_limits<double>::infinity());
    std::vector<std::size_t> bestIndex(ranges.blocks, n);
    forEachBlock(ranges,
                 [&](std::size_t b, std::size_t begin, std::size_t end)
                 {
                     double largest = -std::numeric_limits<double>::infinity();
                     std::size_t where = n;
                     for (std::size_t i = begin; i < end; ++i)
                     {
                         const double k = key(i);
                         if (k > largest)
                         {
                             largest = k;
                             where = i;
                         }
                     }
                     bestKey[b] = largest;
                     bestIndex[b] = where;
                 });
    std::size_t winner = 0;
    for (std::size_t b = 1; b < ranges.blocks; ++b)
        if (bestKey[b] > bestKey[winner]) winner = b;
    return bestIndex[winner];
}

} // namespace mps
