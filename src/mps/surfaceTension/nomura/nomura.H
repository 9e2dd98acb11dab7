/*---------------------------------------------------------------------------*\
Class
    mps::surfaceTensionModels::nomura

Description
    The paper's curvature (Nomura et al. 2001; paper eq. 7-12), faithfully:

        n_st1_i = #{fluid j != i : r_ij <= re_st},
        n_st2_i = #{fluid j != i : r_ij <= re_st, n_st1_j >= n_st1_i}
        (ties kept [decision, method.md section 4]),
        theta = (n_st2 / n_flat) pi/2,   kappa = 2 cos(theta) / re_st,

    n_flat the count of a particle on a flat lattice surface (17 at
    re_st = 3.1 l0), so that a flat surface has kappa = 0. Every particle of
    the layer carries the force. Meaningful only for small radii and
    sensitive to the particle arrangement (method.md quotes the figures).

    Usage (system/mpsSchemes)
        surfaceTension:
          model: nomura
          radius: 3.1            # re_st [l0]
          layerThickness: 1.55   # d_st [l0]; default 1.55 with the numberDensity criterion
                                 # (Nomura et al.), 0.8 with auxiliaryCell8 (square-drop
                                 # period at R = 20 l0, doc/surfaceTension.md)
\*---------------------------------------------------------------------------*/
#pragma once

#include "surfaceTension/surfaceTensionModel/surfaceTensionModel.H"

namespace mps::surfaceTensionModels
{

class nomura : public surfaceTensionModel
{
public:
    nomura(const dictionary& dict, const context& c);

    //- n_st2 of a particle on a flat surface of the square lattice (the particle excluded)
    static int flatSurfaceCount(scalar radius, scalar l0);

    void computeCurvature(particles& p, const neighbourList& list, const std::vector<std::uint8_t>& layer,
                          std::vector<std::uint8_t>& carriers) const override;
    std::string description() const override;
    bool distributed() const override { return true; }

protected:
    std::string name() const override { return "nomura"; }

private:
    int flatCount_;
};

} // namespace mps::surfaceTensionModels
