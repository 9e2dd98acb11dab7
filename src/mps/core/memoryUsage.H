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

//- Largest resident set size the process has had so far [bytes]
std::size_t peakResidentBytes();

//- Resident set size now [bytes]; 0 where /proc is not available
std::size_t residentBytes();

//- The part of the resident set that is pages of files: code and data of the executable and the
//  libraries, paged in when first used [bytes]; 0 where /proc is not available
std::size_t fileBackedResidentBytes();

} // namespace mps
