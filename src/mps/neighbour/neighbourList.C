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
    // Visit the 3^nDim cells around particle i; the kernel calls f(j, |r_ij|^2) for each neighbour.
    auto forEachCandidate = [&](std::size_t i, auto&& f)
    {
        const auto c = grid.cellOf(position[i]);
        Eigen::Matrix<std::int64_t, nDim, 1> o = Eigen::Matrix<std::int64_t, nDim, 1>::Constant(-1);
        while (true)
        {
            Eigen::Matrix<std::int64_t, nDim, 1> cc = c + o;
            bool inside = true;
            for (int d = 0; d < nDim; ++d)
            {
                inside = inside && cc[d] >= 0 && cc[d] < grid.count[d];
            }
            if (inside)
            {
                const std::int64_t k = grid.linear(cc);
                for (std::int64_t p = cellStart[k]; p < cellStart[k + 1]; ++p)
                {
                    const std::int32_t j = cellParticles[p];
                    const scalar d2 = (position[j] - position[i]).squaredNorm();
                    if (static_cast<std::size_t>(j) != i && d2 < r2)
                    {
                        f(j, d2);
                    }
                }
            }
            int d = 0;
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

    // Two passes, count then fill, both per particle, so they thread without races. The near list
    // takes the pairs closer than nearRadius in the same visit, in the same order.
    const scalar near2 = nearRadius * nearRadius;
    std::vector<std::int64_t> count(n + 1, 0), nearCount(near ? n + 1 : 0, 0);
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
                        count[i + 1] = c;
                        if (near) nearCount[i + 1] = cNear;
                    });
    offsets_.assign(n + 1, 0);
    std::partial_sum(count.begin(), count.end(), offsets_.begin());
    resizeWithSlack(indices_, offsets_[n]);
    if (near)
    {
        near->radius_ = nearRadius;
        near->offsets_.assign(n + 1, 0);
        std::partial_sum(nearCount.begin(), nearCount.end(), near->offsets_.begin());
        resizeWithSlack(near->indices_, near->offsets_[n]);
    }
    forEachParticle(n,
                    [&](std::size_t i)
                    {
                        std::int64_t k = offsets_[i];
                        std::int64_t kNear = near ? near->offsets_[i] : 0;
                        forEachCandidate(i,
                                         [&](std::int32_t j, scalar d2)
                                         {
                                             indices_[k++] = j;
                                             if (near && d2 < near2) near->indices_[kNear++] = j;
                                         });
                    });
}

} // namespace mps
