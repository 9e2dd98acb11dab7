/*---------------------------------------------------------------------------*\
Class
    mps::neighbourList

Description
    Cell-linked-list neighbour search in O(N), stored as a compressed-row
    (CSR) list: the neighbours of particle i are
    indices()[offsets()[i] .. offsets()[i+1]).

    The list is built with radius = largest effective radius + skin, so it
    stays valid while no particle has moved more than skin/2 since the build
    (a Verlet list); the operators still apply the exact radius of each
    kernel.

    sortByCell() gives the permutation that orders particles by cell and,
    within a cell, by id. The order depends only on positions and ids, so a
    restarted run sees the same order, and the same round-off, as an
    uninterrupted one.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <cstdint>
#include <span>
#include <vector>

namespace mps
{

class neighbourList
{
public:
    //- Build the list for all pairs closer than radius
    void build(const std::vector<vector>& position, scalar radius);

    //- Build this list and, in the same pass, the list of its pairs closer than nearRadius (for
    //  the kernels of smaller radius), in this list's order: a sum over the near list adds the
    //  same terms in the same order as over this one, less those beyond nearRadius
    void build(const std::vector<vector>& position, scalar radius, neighbourList& near, scalar nearRadius);

    std::span<const std::int32_t> neighbours(std::size_t i) const
    {
        return {indices_.data() + offsets_[i], indices_.data() + offsets_[i + 1]};
    }

    const std::vector<std::int64_t>& offsets() const { return offsets_; }
    const std::vector<std::int32_t>& indices() const { return indices_; }

    //- Radius the list was built with [m]
    scalar radius() const { return radius_; }

    //- Permutation ordering particles by (cell of side cellSize, id)
    static std::vector<std::int32_t> sortByCell(const std::vector<vector>& position,
                                                const std::vector<std::int64_t>& id, scalar cellSize);

private:
    void build(const std::vector<vector>& position, scalar radius, neighbourList* near, scalar nearRadius);

    scalar radius_ = 0.0;
    std::vector<std::int64_t> offsets_;
    std::vector<std::int32_t> indices_;
    //- Threaded builds: each thread's part of indices_, kept across builds
    std::vector<std::vector<std::int32_t>> blockBuffers_;
};

} // namespace mps
