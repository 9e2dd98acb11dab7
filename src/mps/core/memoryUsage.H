/*---------------------------------------------------------------------------*\
Description
    Resident memory of this process, for the run summary and the benchmark's
    bytes per particle (Linux: getrusage, /proc/self/statm and /proc/self/status).
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>

namespace mps
{

//- Keep freed memory in the process instead of returning it to the kernel. The PPE matrix and
//  Trilinos' views are freed and allocated again every step; glibc would hand each large block
//  back (munmap) and the next step would page-fault it in again, which cost a quarter of the run.
void retainFreedMemory();

//- Physical memory of the machine [bytes]; 0 where it cannot be read
std::size_t physicalMemoryBytes();

//- Memory the solver takes per particle [bytes]: the slope of its peak between 25 000 and
//  100 000 particles, 1673 and 1741 bytes (doc/benchmarks.md), rounded up
inline constexpr std::size_t solverBytesPerParticle = 1750;

//- Largest resident set size the process has had so far [bytes]
std::size_t peakResidentBytes();

//- Resident set size now [bytes]; 0 where /proc is not available
std::size_t residentBytes();

//- The part of the resident set that is pages of files: code and data of the executable and the
//  libraries, paged in when first used [bytes]; 0 where /proc is not available
std::size_t fileBackedResidentBytes();

} // namespace mps
