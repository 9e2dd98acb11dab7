/*---------------------------------------------------------------------------*\
Class
    mps::parallel::communicator

Description
    The one place that calls MPI. The particles of a run over several ranks
    (mpsOvertoppingFoam -parallel) are split by space (domainDecomposition);
    what the ranks tell each other goes through this class: reductions (the
    time step, counts, sums of the function objects), an exclusive scan (the
    global numbering of the pressure rows) and exchanges of byte buffers (the
    particles that migrate and the halo copies, see particleDistribution).

    Without MPI initialised (a serial program, a unit test that does not
    start MPI) it is a communicator of one rank that makes no MPI call, so a
    serial run pays nothing for it.

    Counts and sizes are 64-bit in the interface; a single message is limited
    to 2^31 - 1 bytes (MPI's int counts), which a halo of 10^8 particles
    would need before it mattered.
\*---------------------------------------------------------------------------*/
#pragma once

#include "parallel/byteBuffer.H"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace mps::parallel
{

//- An error that every rank of the run has met, with the same message (communicator::firstError):
//  rank 0 says it, and every rank stops on its own, without MPI_Abort
class collectiveError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

class communicator
{
public:
    //- All the ranks of the run (MPI_COMM_WORLD), or one rank when MPI is not initialised
    static communicator world();
    //- A communicator of this rank alone (MPI_COMM_SELF semantics, no MPI call)
    static communicator self();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }
    bool parallel() const { return size_ > 1; }
    //- The MPI communicator's Fortran handle (MPI_Comm_f2c gives it back), for the libraries
    //  that take one (Zoltan2, Tpetra); -1 for a communicator without MPI
    int mpiHandle() const { return handle_; }

    // Reductions over all ranks; every rank gets the result
    double sum(double x) const;
    double max(double x) const;
    double min(double x) const;
    std::int64_t sum(std::int64_t x) const;
    std::int64_t max(std::int64_t x) const;
    std::int64_t min(std::int64_t x) const;
    //- Is x true on some rank?
    bool any(bool x) const;
    //- Element by element, in place
    void sum(std::vector<double>& x) const;
    void max(std::vector<double>& x) const;
    void sum(std::vector<std::int64_t>& x) const;
    //- The sum of x over the ranks below this one (0 on rank 0)
    std::int64_t exclusiveSum(std::int64_t x) const;

    //- Every rank's x, in rank order
    template <class T> std::vector<T> allGather(const T& x) const
    {
        static_assert(std::is_trivially_copyable_v<T>);
        std::vector<T> all(static_cast<std::size_t>(size_));
        allGatherBytes(&x, sizeof(T), all.data());
        return all;
    }

    //- The bytes of every rank, in rank order, on every rank
    std::vector<byteBuffer> allGather(const byteBuffer& mine) const;
    //- The bytes of every rank on the master (empty elsewhere)
    std::vector<byteBuffer> gatherToMaster(const byteBuffer& mine) const;

    //- Each rank sends out[r] to rank r (out has size() entries, empty for none) and gets what
    //  every rank sent it, in rank order. Collective: the sizes are agreed first.
    std::vector<byteBuffer> exchange(const std::vector<byteBuffer>& out) const;
    //- The same when the sizes to receive are known (inSize[r] bytes from rank r; 0 for none):
    //  point-to-point messages to and from only the ranks that have some
    std::vector<byteBuffer> exchange(const std::vector<byteBuffer>& out, const std::vector<std::int64_t>& inSize) const;

    //- The first non-empty message of the ranks (in rank order, "on rank r: " in front when the run
    //  has several), on every rank; empty when no rank has one. Collective: a rank that met an
    //  error tells the others, and all stop with the same diagnosis instead of waiting.
    std::string firstError(const std::string& mine) const;

    //- The master's text on every rank
    void broadcast(std::string& text) const;

    void barrier() const;

    //- Stop every rank of the run now (MPI_Abort), with this exit status. For an error that only
    //  some ranks met, which the others would wait for in their next collective forever.
    [[noreturn]] void abort(int status) const;

private:
    communicator(int handle, int rank, int size) : handle_(handle), rank_(rank), size_(size) {}
    void allGatherBytes(const void* mine, std::size_t bytes, void* all) const;

    //- The MPI communicator as its Fortran handle (keeps mpi.h out of this header); -1 for none
    int handle_;
    int rank_;
    int size_;
};

} // namespace mps::parallel
