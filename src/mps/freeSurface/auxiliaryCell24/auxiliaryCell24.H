/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::auxiliaryCell24

Description
    The auxiliary-cell-24 spray criterion delta2 of Gotoh, Ikari, Yagi & Sakai
    (paper eq. 20-21): the ring of 16 auxiliary cells around the 8 of
    auxiliaryCell8 (freeSurface/auxiliaryCells) is walked round, and n_np2 is
    the number of occupied cells in each of the 16 runs of 5 consecutive ring
    cells. [decision, method.md section 3] A surface-layer particle is spray
    unless n_np1 >= 2 and some run has n_np2 >= 4:

        spray = delta0 and n_np1 <= 7 and (n_np1 < 2 or max n_np2 < 4).

    Usage (system/mpsSchemes)
        freeSurface:
          spray: auxiliaryCell24
          cellSize: 1.0       # d_sc [l0]
\*---------------------------------------------------------------------------*/
#pragma once

#include "freeSurface/auxiliaryCells/auxiliaryCells.H"
#include "freeSurface/sprayCriterion/sprayCriterion.H"

namespace mps::freeSurface
{

class auxiliaryCell24 : public sprayCriterion
{
public:
    auxiliaryCell24(const dictionary& dict, scalar l0);

    void markSpray(const particles& p, const neighbourList& list, std::vector<std::uint8_t>& spray) const override;
    scalar reach() const override { return cells_.reach(2); }
    std::string description() const override { return "auxiliaryCell24"; }

private:
    auxiliaryCells cells_;
};

} // namespace mps::freeSurface
