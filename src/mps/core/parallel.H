/*---------------------------------------------------------------------------*\
Description
    The loop wrappers that own every particle loop. A kernel is a callable of
    the particle index i; it writes only to data of particle i, so the loop
    can run threaded and the result does not depend on the thread count.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>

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

} // namespace mps
