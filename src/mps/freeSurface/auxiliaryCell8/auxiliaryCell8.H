/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::auxiliaryCell8

Description
    The auxiliary-cell-8 criterion delta1 of Gotoh, Ikari, Yagi & Sakai
    (paper eq. 16-19): of the 8 auxiliary cells around a particle
    (freeSurface/auxiliaryCells), n_np1 hold at least one other particle. A
    fluid particle is in the surface layer when it satisfies delta0
    (n* < beta n0) and n_np1 <= 7: at least one neighbouring cell is empty.
    The layer, 1-2 particles thick where delta0 is 3-5, is where surface
    tension acts; p = 0 stays on the delta0 set.

    Usage (system/mpsSchemes)
        freeSurface:
          type: auxiliaryCell8
          beta: 0.97          # p = 0 where n* < beta n0
          cellSize: 1.0       # d_sc [l0]
\*---------------------------------------------------------------------------*/
#pragma once

#include "freeSurface/auxiliaryCells/auxiliaryCells.H"
#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"

namespace mps::freeSurface
{

class auxiliaryCell8 : public freeSurfaceCriterion
{
public:
    auxiliaryCell8(const dictionary& dict, scalar l0);

    void addFields(particles& p) const override { p.addField<std::uint8_t>(layerField); }
    void markSurfaceLayer(const particles& p, const neighbourList& list,
                          std::vector<std::uint8_t>& layer) const override;
    scalar layerReach() const override { return cells().reach(1); }
    bool hasOwnLayer() const override { return true; }
    std::string description() const override;

private:
    scalar l0_;
};

} // namespace mps::freeSurface
