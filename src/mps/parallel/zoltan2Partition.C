// The translation unit with Zoltan2's headers (slow to compile: keep them here).
#include "parallel/zoltan2Partition.H"

#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>

#include <mpi.h>

#include <stdexcept>

namespace mps::parallel
{

domainDecomposition zoltan2Partition(const communicator& comm, const std::vector<vector>& positions, std::size_t count,
                                     const std::string& method)
{
    if (!comm.parallel()) return domainDecomposition();
    using userTypes = Zoltan2::BasicUserTypes<scalar, int, long long>;
    using adapterType = Zoltan2::BasicVectorAdapter<userTypes>;

    const auto first = comm.exclusiveSum(static_cast<std::int64_t>(count));
    std::vector<long long> ids(count);
    std::vector<scalar> coordinates[nDim];
    for (int d = 0; d < nDim; ++d) coordinates[d].resize(count);
    for (std::size_t i = 0; i < count; ++i)
    {
        ids[i] = static_cast<long long>(first + static_cast<std::int64_t>(i));
        for (int d = 0; d < nDim; ++d) coordinates[d][i] = positions[i][d];
    }
    adapterType adapter(static_cast<int>(count), ids.data(), coordinates[0].data(),
                        nDim > 1 ? coordinates[1].data() : nullptr, nDim > 2 ? coordinates[nDim - 1].data() : nullptr);

    Teuchos::ParameterList parameters("zoltan2");
    parameters.set("algorithm", std::string("multijagged"));
    parameters.set("num_global_parts", comm.size());
    parameters.set("mj_keep_part_boxes", true);
    if (method == "rcb")
        parameters.set("mj_enable_rcb", true);
    else if (method != "multiJagged")
        throw std::logic_error("zoltan2Partition: no method '" + method + "'");
    parameters.set("imbalance_tolerance", 1.02);
    Zoltan2::PartitioningProblem<adapterType> problem(&adapter, &parameters, MPI_Comm_f2c(comm.mpiHandle()));
    problem.solve();

    const auto& parts = problem.getSolution().getPartBoxesView();
    if (parts.size() != static_cast<std::size_t>(comm.size()))
    {
        throw std::runtime_error("Zoltan2 made " + std::to_string(parts.size()) + " parts for "
                                 + std::to_string(comm.size()) + " ranks");
    }
    std::vector<box> boxes(parts.size());
    for (const auto& part : parts)
    {
        const auto r = static_cast<std::size_t>(part.getpId());
        for (int d = 0; d < nDim; ++d)
        {
            boxes.at(r).lower[d] = part.getlmins()[d];
            boxes.at(r).upper[d] = part.getlmaxs()[d];
        }
    }
    return domainDecomposition(std::move(boxes));
}

} // namespace mps::parallel
