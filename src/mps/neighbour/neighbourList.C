#include "neighbour/neighbourList.H"

#include "core/parallel.H"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mps
{

namespace
{

//- A uniform grid of cells over the bounding box of the particles
struct cellGrid
{
    vector origin;
    scalar size;
    Eigen::Matrix<std::int64_t, nDim, 1> count;

    cellGrid(const std::vector<vector>& position, scalar cellSize) : size(cellSize)
    {
        vector lo = vector::Constant(0.0);
        vector hi = vector::Constant(0.0);
        if (!position.empty())
        {
            lo = position[0];
            hi = position[0];
            for (const vector& x : position)
            {
                lo = lo.cwiseMin(x);
                hi = hi.cwiseMax(x);
            }
        }
        origin = lo;
        for (int d = 0; d < nDim; ++d)
        {
            count[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) / size)) + 1;
        }
    }

    Eigen::Matrix<std::int64_t, nDim, 1> cellOf(const vector& x) const
    {
        Eigen::Matrix<std::int64_t, nDim, 1> c;
        for (int d = 0; d < nDim; ++d)
        {
            c[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x[d] - origin[d]) / size)), 0,
                                            count[d] - 1);
        }
        return c;
    }

    std::int64_t linear(const Eigen::Matrix<std::int64_t, nDim, 1>& c) const
    {
        std::int64_t index = 0;
        for (int d = nDim - 1; d >= 0; --d)
        {
            index = index * count[d] + c[d];
        }
        return index;
    }

    std::int64_t total() const { return count.prod(); }
};

} // namespace

std::vector<std::int32_t> neighbourList::sortByCell(const std::vector<vector>& position,
                                                    const std::vector<std::int64_t>& id, scalar cellSize)
{
    const cellGrid grid(position, cellSize);
    std::vector<std::int64_t> cell(position.size());
    for (std::size_t i = 0; i < position.size(); ++i)
    {
        cell[i] = grid.linear(grid.cellOf(position[i]));
    }
    std::vector<std::int32_t> order(position.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::int32_t a, std::int32_t b) { return cell[a] != cell[b] ? cell[a] < cell[b] : id[a] < id[b]; });
    return order;
}

void neighbourList::build(const std::vector<vector>& position, scalar radius) { build(position, radius, nullptr, 0.0); }

void neighbourList::build(const std::vector<vector>& position, scalar radius, neighbourList& near, scalar nearRadius)
{
    build(position, radius, &near, nearRadius);
}

void neighbourList::build(const std::vector<vector>& position, scalar radius, neighbourList* near, scalar nearRadius)
{
    radius_ = radius;
    const std::size_t n = position.size();
    const cellGrid grid(position, searchCellSize(radius));
    const std::int64_t reach = 2; // cells of half the radius: neighbours are within two of them

    // Counting sort of the particles into cells: cellStart is a CSR over cells.
    const std::int64_t nCells = grid.total();
    std::vector<std::int64_t> cellOfParticle(n);
    std::vector<std::int64_t> cellStart(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        cellOfParticle[i] = grid.linear(grid.cellOf(position[i]));
        ++cellStart[cellOfParticle[i] + 1];
    }
    std::partial_sum(cellStart.begin(), cellStart.end(), cellStart.begin());
    std::vector<std::int32_t> cellParticles(n);
    {
        std::vector<std::int64_t> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
        {
            cellParticles[fill[cellOfParticle[i]]++] = static_cast<std::int32_t>(i);
        }
    }

    const scalar r2 = radius * radius;
    // Visit the cells within `reach` of particle i's; the kernel calls f(j, |r_ij|^2) for each
    // neighbour. A row of cells along x is one stretch of cellParticles; the rows go up in y (and
    // z), so particles stored in this cell order come in increasing index.
    auto forEachCandidate = [&](std::size_t i, auto&& f)
    {
        const auto c = grid.cellOf(position[i]);
        const std::int64_t xFirst = std::max<std::int64_t>(c[0] - reach, 0);
        const std::int64_t xLast = std::min<std::int64_t>(c[0] + reach, grid.count[0] - 1);
        Eigen::Matrix<std::int64_t, nDim, 1> o = Eigen::Matrix<std::int64_t, nDim, 1>::Constant(-reach);
        o[0] = 0;
        while (true)
        {
            Eigen::Matrix<std::int64_t, nDim, 1> cc = c + o;
            bool inside = true;
            for (int d = 1; d < nDim; ++d)
            {
                inside = inside && cc[d] >= 0 && cc[d] < grid.count[d];
            }
            if (inside)
            {
                cc[0] = xFirst;
                const std::int64_t first = cellStart[grid.linear(cc)];
                cc[0] = xLast;
                const std::int64_t last = cellStart[grid.linear(cc) + 1];
                for (std::int64_t p = first; p < last; ++p)
                {
                    const std::int32_t j = cellParticles[p];
                    const scalar d2 = (position[j] - position[i]).squaredNorm();
                    if (static_cast<std::size_t>(j) != i && d2 < r2)
                    {
                        f(j, d2);
                    }
                }
            }
            int d = 1;
            while (d < nDim && ++o[d] > reach)
            {
                o[d] = -reach;
                ++d;
            }
            if (d == nDim)
            {
                break;
            }
        }
    };

    // One pass: each thread takes a block of particles in order and appends their neighbours to a
    // buffer of its own (block 0's is the list's own array); the blocks are joined in order, so the
    // list is the same for any thread count. The near list takes the pairs closer than nearRadius
    // in the same visit, in the same order.
    const scalar near2 = nearRadius * nearRadius;
    const int blocks =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threadCount()), std::max<std::size_t>(n, 1)));
    // The sizes of the last list reserve the buffers; a first build counts them (growing by
    // doubling would leave the heap with the list's size twice over in free pieces).
    std::size_t expected = indices_.size(), expectedNear = near ? near->indices_.size() : 0;
    if (expected == 0)
    {
        std::vector<std::size_t> counts(2 * static_cast<std::size_t>(blocks), 0);
        forEachBlock(n, blocks,
                     [&](int b, std::size_t begin, std::size_t end)
                     {
                         for (std::size_t i = begin; i < end; ++i)
                             forEachCandidate(i,
                                              [&](std::int32_t, scalar d2)
                                              {
                                                  ++counts[2 * b];
                                                  counts[2 * b + 1] += d2 < near2;
                                              });
                     });
        for (int b = 0; b < blocks; ++b)
        {
            expected += counts[2 * b];
            expectedNear += counts[2 * b + 1];
        }
    }
    std::vector<std::vector<std::int32_t>> wide(blocks), close(near ? blocks : 0);
    wide[0].swap(indices_);
    if (near) close[0].swap(near->indices_);
    offsets_.resize(n + 1);
    if (near)
    {
        near->radius_ = nearRadius;
        near->offsets_.resize(n + 1);
    }
    forEachBlock(n, blocks,
                 [&](int b, std::size_t begin, std::size_t end)
                 {
                     // Room for this block's share of the last list: a buffer that has less gets that
                     // and 1/16 more (growing by doubling would leave garbage twice the list's size).
                     auto reserveShare = [&](std::vector<std::int32_t>& v, std::size_t total)
                     {
                         const std::size_t share = total * (end - begin) / std::max<std::size_t>(n, 1);
                         if (v.capacity() < share) v.reserve(share + share / 16);
                     };
                     auto& w = wide[b];
                     w.clear();
                     reserveShare(w, expected);
                     std::vector<std::int32_t>* c = near ? &close[b] : nullptr;
                     if (c)
                     {
                         c->clear();
                         reserveShare(*c, expectedNear);
                     }
                     for (std::size_t i = begin; i < end; ++i)
                     {
                         offsets_[i] = static_cast<std::int64_t>(w.size()); // within the block, for now
                         if (c) near->offsets_[i] = static_cast<std::int64_t>(c->size());
                         forEachCandidate(i,
                                          [&](std::int32_t j, scalar d2)
                                          {
                                              w.push_back(j);
                                              if (c && d2 < near2) c->push_back(j);
                                          });
                     }
                 });
    // Join the blocks: block b's offsets move up by the sizes of the blocks before it.
    auto join = [&](std::vector<std::vector<std::int32_t>>& parts, std::vector<std::int64_t>& offsets,
                    std::vector<std::int32_t>& into)
    {
        std::size_t total = 0;
        for (const auto& part : parts) total += part.size();
        into.swap(parts[0]);
        // Too small for all blocks, or grown by doubling (a first build): room for the total and 1/16.
        if (total > into.capacity() || into.capacity() > total + total / 8)
        {
            std::vector<std::int32_t> bigger;
            bigger.reserve(total + total / 16);
            bigger.insert(bigger.end(), into.begin(), into.end());
            into.swap(bigger);
        }
        std::size_t base = into.size();
        for (int b = 1; b < blocks; ++b)
        {
            for (std::size_t i = n * static_cast<std::size_t>(b) / static_cast<std::size_t>(blocks);
                 i < n * static_cast<std::size_t>(b + 1) / static_cast<std::size_t>(blocks); ++i)
                offsets[i] += static_cast<std::int64_t>(base);
            into.insert(into.end(), parts[b].begin(), parts[b].end());
            base += parts[b].size();
        }
        offsets[n] = static_cast<std::int64_t>(total);
    };
    join(wide, offsets_, indices_);
    if (near) join(close, near->offsets_, near->indices_);
}

} // namespace mps
