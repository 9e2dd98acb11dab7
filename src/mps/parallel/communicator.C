#include "parallel/communicator.H"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace mps::parallel
{

namespace
{

MPI_Comm mpiComm(int handle) { return MPI_Comm_f2c(handle); }

int intCount(std::size_t bytes)
{
    if (bytes > static_cast<std::size_t>(INT_MAX))
        throw std::length_error("an MPI message of " + std::to_string(bytes) + " bytes (more than 2^31 - 1)");
    return static_cast<int>(bytes);
}

template <class T> T reduce(int handle, int size, T x, MPI_Datatype type, MPI_Op op)
{
    if (size == 1) return x;
    T result;
    MPI_Allreduce(&x, &result, 1, type, op, mpiComm(handle));
    return result;
}

template <class T> void reduceInPlace(int handle, int size, std::vector<T>& x, MPI_Datatype type, MPI_Op op)
{
    if (size == 1 || x.empty()) return;
    MPI_Allreduce(MPI_IN_PLACE, x.data(), intCount(x.size()), type, op, mpiComm(handle));
}

} // namespace

communicator communicator::world()
{
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    if (!initialised || finalised) return self();
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return communicator(MPI_Comm_c2f(MPI_COMM_WORLD), rank, size);
}

communicator communicator::self() { return communicator(-1, 0, 1); }

double communicator::sum(double x) const { return reduce(handle_, size_, x, MPI_DOUBLE, MPI_SUM); }
double communicator::max(double x) const { return reduce(handle_, size_, x, MPI_DOUBLE, MPI_MAX); }
double communicator::min(double x) const { return reduce(handle_, size_, x, MPI_DOUBLE, MPI_MIN); }
std::int64_t communicator::sum(std::int64_t x) const { return reduce(handle_, size_, x, MPI_INT64_T, MPI_SUM); }
std::int64_t communicator::max(std::int64_t x) const { return reduce(handle_, size_, x, MPI_INT64_T, MPI_MAX); }
std::int64_t communicator::min(std::int64_t x) const { return reduce(handle_, size_, x, MPI_INT64_T, MPI_MIN); }
bool communicator::any(bool x) const { return reduce<int>(handle_, size_, x ? 1 : 0, MPI_INT, MPI_LOR) != 0; }
void communicator::sum(std::vector<double>& x) const { reduceInPlace(handle_, size_, x, MPI_DOUBLE, MPI_SUM); }
void communicator::max(std::vector<double>& x) const { reduceInPlace(handle_, size_, x, MPI_DOUBLE, MPI_MAX); }
void communicator::sum(std::vector<std::int64_t>& x) const { reduceInPlace(handle_, size_, x, MPI_INT64_T, MPI_SUM); }

std::int64_t communicator::exclusiveSum(std::int64_t x) const
{
    if (size_ == 1) return 0;
    std::int64_t below = 0;
    MPI_Exscan(&x, &below, 1, MPI_INT64_T, MPI_SUM, mpiComm(handle_));
    return rank_ == 0 ? 0 : below; // MPI leaves rank 0's result undefined
}

void communicator::allGatherBytes(const void* mine, std::size_t bytes, void* all) const
{
    if (size_ == 1)
    {
        std::memcpy(all, mine, bytes);
        return;
    }
    MPI_Allgather(mine, intCount(bytes), MPI_BYTE, all, intCount(bytes), MPI_BYTE, mpiComm(handle_));
}

namespace
{

//- Counts to displacements; the total
std::vector<int> displacements(const std::vector<int>& counts, std::size_t& total)
{
    std::vector<int> at(counts.size(), 0);
    std::size_t sum = 0;
    for (std::size_t r = 0; r < counts.size(); ++r)
    {
        at[r] = intCount(sum);
        sum += static_cast<std::size_t>(counts[r]);
    }
    intCount(sum);
    total = sum;
    return at;
}

std::vector<byteBuffer> split(const byteBuffer& all, const std::vector<int>& counts, const std::vector<int>& at)
{
    std::vector<byteBuffer> parts(counts.size());
    for (std::size_t r = 0; r < counts.size(); ++r)
        parts[r].assign(all.begin() + at[r], all.begin() + at[r] + counts[r]);
    return parts;
}

} // namespace

std::vector<byteBuffer> communicator::allGather(const byteBuffer& mine) const
{
    if (size_ == 1) return {mine};
    const std::vector<int> counts = allGather<int>(intCount(mine.size()));
    std::size_t total = 0;
    const std::vector<int> at = displacements(counts, total);
    byteBuffer all(total);
    MPI_Allgatherv(mine.data(), intCount(mine.size()), MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE,
                   mpiComm(handle_));
    return split(all, counts, at);
}

std::vector<byteBuffer> communicator::gatherToMaster(const byteBuffer& mine) const
{
    if (size_ == 1) return {mine};
    const int count = intCount(mine.size());
    std::vector<int> counts(master() ? size_ : 0);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, mpiComm(handle_));
    std::size_t total = 0;
    const std::vector<int> at = master() ? displacements(counts, total) : std::vector<int>{};
    byteBuffer all(total);
    MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), at.data(), MPI_BYTE, 0, mpiComm(handle_));
    return master() ? split(all, counts, at) : std::vector<byteBuffer>{};
}

std::vector<byteBuffer> communicator::exchange(const std::vector<byteBuffer>& out) const
{
    if (out.size() != static_cast<std::size_t>(size_))
        throw std::logic_error("communicator::exchange: one buffer a rank expected");
    if (size_ == 1) return out;
    std::vector<int> sendCounts(size_), receiveCounts(size_);
    for (int r = 0; r < size_; ++r) sendCounts[r] = intCount(out[r].size());
    MPI_Alltoall(sendCounts.data(), 1, MPI_INT, receiveCounts.data(), 1, MPI_INT, mpiComm(handle_));
    std::vector<std::int64_t> inSize(receiveCounts.begin(), receiveCounts.end());
    return exchange(out, inSize);
}

std::vector<byteBuffer> communicator::exchange(const std::vector<byteBuffer>& out,
                                               const std::vector<std::int64_t>& inSize) const
{
    if (out.size() != static_cast<std::size_t>(size_) || inSize.size() != out.size())
        throw std::logic_error("communicator::exchange: one buffer and one size a rank expected");
    if (size_ == 1) return out;
    std::vector<byteBuffer> in(size_);
    std::vector<MPI_Request> requests;
    requests.reserve(2 * size_);
    constexpr int tag = 17;
    for (int r = 0; r < size_; ++r)
    {
        if (inSize[r] == 0) continue;
        in[r].resize(static_cast<std::size_t>(inSize[r]));
        requests.emplace_back();
        MPI_Irecv(in[r].data(), intCount(in[r].size()), MPI_BYTE, r, tag, mpiComm(handle_), &requests.back());
    }
    for (int r = 0; r < size_; ++r)
    {
        if (out[r].empty()) continue;
        requests.emplace_back();
        MPI_Isend(out[r].data(), intCount(out[r].size()), MPI_BYTE, r, tag, mpiComm(handle_), &requests.back());
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    return in;
}

std::string communicator::firstError(const std::string& mine) const
{
    if (size_ == 1) return mine;
    if (!any(!mine.empty())) return {};
    const std::vector<byteBuffer> all = allGather(byteBuffer(mine.begin(), mine.end()));
    for (int r = 0; r < size_; ++r)
        if (!all[r].empty()) return "on rank " + std::to_string(r) + ": " + std::string(all[r].begin(), all[r].end());
    return {};
}

void communicator::broadcast(std::string& text) const
{
    if (size_ == 1) return;
    std::int64_t length = static_cast<std::int64_t>(text.size());
    MPI_Bcast(&length, 1, MPI_INT64_T, 0, mpiComm(handle_));
    text.resize(static_cast<std::size_t>(length));
    MPI_Bcast(text.data(), intCount(text.size()), MPI_CHAR, 0, mpiComm(handle_));
}

void communicator::barrier() const
{
    if (size_ > 1) MPI_Barrier(mpiComm(handle_));
}

void communicator::abort(int status) const
{
    if (handle_ >= 0 && size_ > 1) MPI_Abort(mpiComm(handle_), status);
    std::exit(status);
}

} // namespace mps::parallel
