/*---------------------------------------------------------------------------*\
Class
    mps::regularisations::shifting

Description
    Fickian particle shifting (Xu, Stansby & Laurence 2009; Lind, Xu, Stansby
    & Rogers 2012, doi:10.1016/j.jcp.2011.10.027) in MPS form: each fluid
    particle moves down the gradient of the particle concentration,

        dr_i = -A l0 |u_i| dt R_i,    R_i = (D/n0) sum_j r_ij w_ij / |r_ij|^2

    over all neighbours within `radius` (R is zero on the full lattice and
    points towards the denser side of a disordered stencil), so that the
    particles spread evenly. The shift is proportional to the distance
    travelled in the step (Lind's scaling), so it does not grow as deltaT
    shrinks; it is capped at `maxShift` l0 a step. Velocities are not changed.

    At the free surface R points into the water because the stencil is
    truncated, not because the particles are disordered: particles flagged
    free surface in the last pressure step, and their neighbours within the
    radius, are not shifted (nothing is shifted before the first pressure
    step, when no particle is flagged yet) (a simplification of the free-surface correction
    of Lind et al. and of Khayyer, Gotoh & Shimizu 2017).

    The pass reads the positions as they were before it, so the result
    depends neither on the loop order nor on the number of threads.

    Usage (system/mpsSchemes)
        regularisation:
          type: shifting
          coefficient: 2      # A [-]
          radius: 2.1         # [l0]
          maxShift: 0.1       # [l0] a step
\*---------------------------------------------------------------------------*/
#pragma once

#include "regularisation/particleRegularisation/particleRegularisation.H"

namespace mps::regularisations
{

class shifting : public particleRegularisation
{
public:
    shifting(const dictionary& dict, scalar l0);

    correction apply(particles& p, const neighbourList& list, scalar dt, bool predicted) const override;

    scalar reach() const override { return radius_; }

    std::string description() const override;

private:
    scalar l0_;
    //- A [-]
    scalar coefficient_;
    //- [m]
    scalar radius_;
    //- [m] a step
    scalar maxShift_;
    //- n0 of the radius [-]
    scalar n0_;
};

} // namespace mps::regularisations
