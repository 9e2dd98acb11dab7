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

//- Resize to `size`; when that needs more room, the old array goes first and the new one has 1/16
//  to spare (a plain resize would double the capacity, and hold both arrays while it copies)
void resizeWithSlack(std::vector<std::int32_t>& v, std::size_t size)
{
    if (size > v.capacity())
    {
        v = std::vector<std::int32_t>();
        v.reserve(size + size / 16);
    }
    v.resize(size);
}

//- After appending: an array that grew by doubling gets room for its size and 1/16
void keepSlack(std::vector<std::int32_t>& v)
{
    if (v.capacity() > v.size() + v.size() / 8)
    {
        std::vector<std::int32_t> fitted;
        fitted.reserve(v.size() + v.size() / 16);
        fitted.assign(v.begin(), v.end());
        v.swap(fitted);
    }
}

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
    const cellGrid grid(position, radius);

    // Counting sort of the particles into cells: cellStart is a CSR over cells.
    const std::int64_t nCells = grid.total();
    std::vector<std::int64_t> cellOfParticle(n);
    std::vector<std::int64_t> cellStart(nCells + 1, 0);
    forEachParticle(n, [&](std::size_t i) { cellOfParticle[i] = grid.linear(grid.cellOf(position[i])); });
    for (std::size_t i = 0; i < n; ++i) ++cellStart[cellOfParticle[i] + 1];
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
    // Visit the 3^nDim cells around particle i; the kernel calls f(j, |r_ij|^2) for each neighbour.
    // The three cells of a row along x are one stretch of cellParticles, visited in one loop (in
    // the order of visiting them one by one).
    auto forEachCandidate = [&](std::size_t i, auto&& f)
    {
        const auto c = grid.cellOf(position[i]);
        const std::int64_t xFirst = std::max<std::int64_t>(c[0] - 1, 0);
        const std::int64_t xLast = std::min<std::int64_t>(c[0] + 1, grid.count[0] - 1);
        Eigen::Matrix<std::int64_t, nDim, 1> o = Eigen::Matrix<std::int64_t, nDim, 1>::Constant(-1);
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
            while (d < nDim && ++o[d] > 1)
            {
                o[d] = -1;
                ++d;
            }
            if (d == nDim)
            {
                break;
            }
        }
    };

    // The near list takes the pairs closer than nearRadius in the same visit, in the same order.
    const scalar near2 = nearRadius * nearRadius;
    offsets_.resize(n + 1);
    if (near)
    {
        near->radius_ = nearRadius;
        near->offsets_.resize(n + 1);
    }
    // Count each particle's neighbours into the offsets, and give the arrays room for them.
    auto count = [&]()
    {
        std::vector<std::int64_t> counts(n + 1, 0), nearCounts(near ? n + 1 : 0, 0);
        forEachParticle(n,
                        [&](std::size_t i)
                        {
                            std::int64_t c = 0, cNear = 0;
                            forEachCandidate(i,
                                             [&](std::int32_t, scalar d2)
                                             {
                                                 ++c;
                                                 cNear += d2 < near2;
                                             });
                            counts[i + 1] = c;
                            if (near) nearCounts[i + 1] = cNear;
                        });
        std::partial_sum(counts.begin(), counts.end(), offsets_.begin());
        resizeWithSlack(indices_, static_cast<std::size_t>(offsets_[n]));
        if (near)
        {
            std::partial_sum(nearCounts.begin(), nearCounts.end(), near->offsets_.begin());
            resizeWithSlack(near->indices_, static_cast<std::size_t>(near->offsets_[n]));
        }
    };
    // Append the neighbours of particles [begin, end) to `wide` and `close` (the near list's), and
    // set their offsets within those arrays.
    auto append =
        [&](std::size_t begin, std::size_t end, std::vector<std::int32_t>& wide, std::vector<std::int32_t>& close)
    {
        for (std::size_t i = begin; i < end; ++i)
        {
            offsets_[i] = static_cast<std::int64_t>(wide.size());
            if (near) near->offsets_[i] = static_cast<std::int64_t>(close.size());
            forEachCandidate(i,
                             [&](std::int32_t j, scalar d2)
                             {
                                 wide.push_back(j);
                                 if (near && d2 < near2) close.push_back(j);
                             });
        }
    };
    std::vector<std::int32_t> noNear;
    std::vector<std::int32_t>& nearIndices = near ? near->indices_ : noNear;
    const blockRanges ranges = threadBlocks(n);
    if (ranges.blocks == 1)
    {
        // One thread: one pass, appending to the arrays, which keep their room from the last build
        // (a first build counts first: growing by doubling would leave the list's size twice over
        // in free pieces of the heap).
        if (indices_.capacity() == 0) count();
        indices_.clear();
        nearIndices.clear();
        append(0, n, indices_, nearIndices);
        offsets_[n] = static_cast<std::int64_t>(indices_.size());
        keepSlack(indices_);
        if (near)
        {
            near->offsets_[n] = static_cast<std::int64_t>(near->indices_.size());
            keepSlack(near->indices_);
        }
        return;
    }
    // Threads: each takes a block of particles in order and appends their neighbours to a buffer of
    // its own, kept across builds; the blocks are then copied into place in order, so the lists are
    // the ones one thread makes.
    blockBuffers_.resize(ranges.blocks);
    if (near) near->blockBuffers_.resize(ranges.blocks);
    forEachBlock(ranges,
                 [&](std::size_t b, std::size_t begin, std::size_t end)
                 {
                     // The buffers are moved out while they fill: two threads appending to vectors
                     // side by side in blockBuffers_ would share the cache line of their end pointers.
                     std::vector<std::int32_t> wide = std::move(blockBuffers_[b]), close;
                     if (near) close = std::move(near->blockBuffers_[b]);
                     wide.clear();
                     close.clear();
                     append(begin, end, wide, close); // offsets within the block, for now
                     blockBuffers_[b] = std::move(wide);
                     if (near) near->blockBuffers_[b] = std::move(close);
                 });
    auto place = [&](neighbourList& list)
    {
        std::vector<std::int64_t> start(ranges.blocks + 1, 0);
        for (std::size_t b = 0; b < ranges.blocks; ++b)
            start[b + 1] = start[b] + static_cast<std::int64_t>(list.blockBuffers_[b].size());
        resizeWithSlack(list.indices_, static_cast<std::size_t>(start[ranges.blocks]));
        forEachBlock(ranges,
                     [&](std::size_t b, std::size_t begin, std::size_t end)
                     {
                         for (std::size_t i = begin; i < end; ++i) list.offsets_[i] += start[b];
                         std::copy(list.blockBuffers_[b].begin(), list.blockBuffers_[b].end(),
                                   list.indices_.begin() + start[b]);
                         keepSlack(list.blockBuffers_[b]);
                     });
        list.offsets_[n] = start[ranges.blocks];
    };
    place(*this);
    if (near) place(*near);
}

} // namespace mps
