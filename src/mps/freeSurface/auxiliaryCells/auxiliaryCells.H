/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::auxiliaryCells

Description
    The auxiliary cells of Gotoh, Ikari, Yagi & Sakai (paper eq. 16-21), which
    the auxiliaryCell8 criterion and the auxiliaryCell24 spray criterion
    count: square cells of side d_sc laid around particle i, the centre cell
    [-d_sc/2, d_sc/2) around it holding i. A cell is occupied when another
    particle (fluid, wall or dummy) lies in it. [decision, method.md
    section 3] d_sc = l0 by default: on the initial lattice each of the 8
    cells around the centre then holds exactly one particle.

    Usage (the freeSurface entry of system/mpsSchemes)
        cellSize: 1.0     # d_sc [l0], in [0.5, 2]
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"

#include <cstdint>

namespace mps
{
class dictionary;
class neighbourList;
} // namespace mps

namespace mps::freeSurface
{

class auxiliaryCells
{
public:
    //- cellSize [l0] from dict
    auxiliaryCells(const dictionary& dict, scalar l0);
    //- cellSize: d_sc [m]
    explicit auxiliaryCells(scalar cellSize) : cellSize_(cellSize) {}

    //- Distance the neighbour list must reach for blocks of `rings` rings of cells
    //  around the centre (1: the 8 cells, 2: the 24)
    scalar reach(int rings) const;

    //- Occupied cells of the block of `rings` rings around particle i, bit (dy + 2) * 5 + (dx + 2)
    std::uint32_t occupancy(const particles& p, const neighbourList& list, std::size_t i, int rings) const;

    //- n_np1: occupied cells of the 8 around the centre
    static int innerCount(std::uint32_t occupied);

    //- max n_np2: the most occupied cells in a run of 5 consecutive cells of the outer ring of 16
    static int largestOuterRun(std::uint32_t occupied);

    //- d_sc [m]
    scalar cellSize() const { return cellSize_; }

private:
    scalar cellSize_;
};

} // namespace mps::freeSurface
