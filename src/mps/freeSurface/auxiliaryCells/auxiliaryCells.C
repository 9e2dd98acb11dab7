#include "freeSurface/auxiliaryCells/auxiliaryCells.H"

#include "io/dictionary.H"
#include "neighbour/neighbourList.H"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace mps::freeSurface
{

namespace
{

constexpr int bit(int dx, int dy) { return (dy + 2) * 5 + (dx + 2); }

//- The 8 cells around the centre
constexpr std::uint32_t innerRing = []()
{
    std::uint32_t mask = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0) mask |= 1u << bit(dx, dy);
    return mask;
}();

//- The 16 cells of the outer ring, in order round the block
constexpr std::array<int, 16> outerRing = {bit(-2, -2), bit(-1, -2), bit(0, -2), bit(1, -2), bit(2, -2), bit(2, -1),
                                           bit(2, 0),   bit(2, 1),   bit(2, 2),  bit(1, 2),  bit(0, 2),  bit(-1, 2),
                                           bit(-2, 2),  bit(-2, 1),  bit(-2, 0), bit(-2, -1)};

} // namespace

auxiliaryCells::auxiliaryCells(const dictionary& dict, scalar l0)
{
    const scalar cellSize = dict.getOrDefault<double>("cellSize", 1.0);
    if (!(cellSize >= 0.5 && cellSize <= 2.0))
        dict.fail("cellSize", "keyword 'cellSize': expected d_sc in [0.5, 2] [l0]");
    cellSize_ = cellSize * l0;
}

scalar auxiliaryCells::reach(int rings) const { return (rings + 0.5) * cellSize_ * std::sqrt(2.0); }

std::uint32_t auxiliaryCells::occupancy(const particles& p, const neighbourList& list, std::size_t i, int rings) const
{
    std::uint32_t mask = 0;
    for (const std::int32_t j : list.neighbours(i))
    {
        const vector d = (p.position[j] - p.position[i]) / cellSize_;
        // The centre cell is [-1/2, 1/2) d_sc around particle i.
        const int dx = static_cast<int>(std::floor(d.x() + 0.5));
        const int dy = static_cast<int>(std::floor(d.y() + 0.5));
        if (std::abs(dx) <= rings && std::abs(dy) <= rings) mask |= 1u << bit(dx, dy);
    }
    return mask;
}

int auxiliaryCells::innerCount(std::uint32_t occupied) { return std::popcount(occupied & innerRing); }

int auxiliaryCells::largestOuterRun(std::uint32_t occupied)
{
    int longestRun = 0;
    for (int start = 0; start < 16; ++start)
    {
        int run = 0;
        for (int k = 0; k < 5; ++k) run += (occupied >> outerRing[(start + k) % 16]) & 1u;
        longestRun = std::max(longestRun, run);
    }
    return longestRun;
}

} // namespace mps::freeSurface
