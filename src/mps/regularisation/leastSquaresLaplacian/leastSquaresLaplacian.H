/*---------------------------------------------------------------------------*\
Class
    mps::velocityFilters::leastSquaresLaplacian

Description
    An artificial viscosity that leaves potential flow alone: each fluid
    particle off the free surface changes its velocity by

        du_i = dt nu_f <lap u>_i,

    <lap u> the least-squares Laplacian (operators/laplacian/leastSquares)
    over the fluid neighbours within the Laplacian radius, exact for a
    quadratic u. The Laplacian of a potential flow's velocity is zero
    (lap grad phi = grad lap phi = 0), so a wave, exact to second order on
    any stencil, keeps its energy, while noise on the particle scale k ~ 1/l0
    decays at a rate of about nu_f k^2. Wall particles take no part: the
    filter sets no condition at a wall, so it makes no viscous boundary layer
    there (a wall's velocity in the fit would damp the wave by nu_f's Stokes
    layer). Where the fit fails (a stencil cut by the free surface or a wall
    to half or less: the layer next to either) and on free-surface particles
    it does nothing. The free-surface flags are those of the last pressure
    step (none in a run's first step).

    The filter is explicit: nu_f dt / l0^2 must stay well under 0.1 (0.01 at
    nu_f = 1e-3 m^2/s, dt = 1e-3 s, l0 = 0.01 m); the viscous time-step limit
    (0.2 l0^2 / nu) takes nu_f with water's nu.

    Usage (system/mpsSchemes)
        velocityFilter:
          type: leastSquaresLaplacian
          viscosity: 1e-3       # nu_f [m^2/s]
          conditionLimit: 0.2   # the fit's, as the Laplacian model's
\*---------------------------------------------------------------------------*/
#pragma once

#include "operators/laplacian/leastSquares/leastSquares.H"
#include "regularisation/velocityFilter/velocityFilter.H"

namespace mps::velocityFilters
{

class leastSquaresLaplacian : public velocityFilter
{
public:
    leastSquaresLaplacian(const dictionary& dict, const kernel::discretisation& disc);

    void velocityChange(const particles& p, const neighbourList& list, scalar dt,
                        std::vector<vector>& du) const override;

    scalar viscosity() const override { return viscosity_; }
    std::string description() const override;

private:
    scalar viscosity_;
    laplacianModels::leastSquaresFit fit_;
};

} // namespace mps::velocityFilters
