/*---------------------------------------------------------------------------*\
Class
    mps::surfaceTensionModels::circleFit

Description
    A robust curvature by a local fit of the surface: in the frame of the
    normal, the outermost fluid particle of each tangential bin of width l0
    within fitRadius is a point of the contour of particle centres; the
    algebraic circle A (s^2 + h^2) + B s + h + D = 0 is fitted to those points
    by least squares (exact for a circle, well-posed for a straight line), its
    curvature is kappa_c = 2A / sqrt(1 + B^2 - 4AD), and the surface, which
    lies l0/2 outside the particle centres, has kappa = kappa_c / (1 +
    kappa_c l0/2). Fewer than three contour points (an isolated particle or
    pair) give kappa = 0.

    The fitted curvatures are then averaged over the layer within
    smoothingRadius (hat weight): on a square lattice a surface of radius
    20 l0 bends by less than one spacing over a short fit, so one fit alone
    cannot see it (doc/validation.md has the figures that chose the
    defaults). The force acts on the layer particles on the contour (none
    further out in their own bin by more than l0/2), so that the force per
    unit length of surface does not grow with its roughness.

    Usage (system/mpsSchemes)
        surfaceTension:
          model: circleFit
          radius: 3.1            # re_st of the normal [l0]
          layerThickness: 0.55   # d_st [l0], default 0.55 on either layer (the force acts
                                 # on the contour only; Laplace pressure at R = 20 l0)
          fitRadius: 6.0         # contour points within [l0]
          smoothingRadius: 6.0   # averaging over the layer [l0], 0 for none
\*---------------------------------------------------------------------------*/
#pragma once

#include "surfaceTension/surfaceTensionModel/surfaceTensionModel.H"

namespace mps::surfaceTensionModels
{

class circleFit : public surfaceTensionModel
{
public:
    circleFit(const dictionary& dict, const context& c);

    void computeCurvature(particles& p, const neighbourList& list, const std::vector<std::uint8_t>& layer,
                          std::vector<std::uint8_t>& carriers) const override;
    scalar reach() const override;
    bool distributed() const override { return true; }

protected:
    std::string name() const override { return "circleFit"; }

private:
    //- [m]
    scalar fitRadius_;
    scalar smoothingRadius_;
};

} // namespace mps::surfaceTensionModels
