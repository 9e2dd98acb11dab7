/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::numberDensity

Description
    The standard free-surface criterion delta0 (Koshizuka & Oka 1996; paper
    eq. 6): a fluid or wall particle is a surface particle when
    n*_i < beta n0. Surface tension, when on, acts on every fluid particle of
    delta0.

    Usage (system/mpsSchemes)
        freeSurface:
          type: numberDensity
          beta: 0.97      # threshold on n* / n0 [-], default 0.97
\*---------------------------------------------------------------------------*/
#pragma once

#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"

namespace mps::freeSurface
{

class numberDensity : public freeSurfaceCriterion
{
public:
    numberDensity(const dictionary& dict, scalar l0);

    void markSurfaceLayer(const particles& p, const neighbourList& list,
                          std::vector<std::uint8_t>& layer) const override;
    scalar layerReach() const override { return 0.0; }
    bool hasOwnLayer() const override { return false; }
};

} // namespace mps::freeSurface
