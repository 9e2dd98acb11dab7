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
    decays at a rate of about nu_f k^2. A wall's own velocity never enters
    the fit: it would be a no-slip condition, whose Stokes layer damps the
    wave. With `walls: none` (the default) wall particles take no part, so
    the filter sets no condition at a wall; with `walls: slip` they enter
    the fit with the mirror image of the particle's velocity,

        u_j = u_i - 2 ((u_i - U_j) . n_i) n_i,

    U_j the wall particle's velocity and n_i the unit normal from the walls
    to particle i (the weighted mean of its wall neighbours' directions):
    zero shear stress and no flow through the wall. In a corner the normal
    is the two walls' mean, and the mirror there only approximate. With
    `walls: zeroGradient` they enter it at the particle's own velocity,
    u_j = u_i: they only complete the fit, so the layer next to a wall is
    filtered by its fluid neighbours and the wall sets no condition at all.
    Where the fit fails (a stencil cut by the free surface, or by a wall it
    leaves out, to half or less: the layer next to either) and on
    free-surface particles it does nothing. The free-surface
    flags are those of the last pressure step (none in a run's first step).

    With `power: 2` the filter is scale-selective: the least-squares
    Laplacian applied twice,

        du_i = -dt nu_f l0^2 <lap <lap u>>_i.

    The fit smooths what it differentiates: on particles its Laplacian of a
    wave of length 3 l0 is a quarter of -k^2, of 2 l0 a tenth, and it is
    largest at about 3 l0. Squared and scaled by l0^2, it damps that
    shortest noise about as the Laplacian of the same nu_f does, and a wave of
    6 l0 half as fast, of 8 l0 about 0.4 times (1/16 of the Laplacian's rate
    at (l0/pi)^2; the unit test), so the particle-scale noise goes while what
    a steep wave stirs up over several spacings is left. The second Laplacian
    is fitted over the neighbours that have a first one (fluid particles off
    the surface whose fit holds), so the layers next to the surface and to a
    wall are filtered less or not at all.

    The filter is explicit: nu_f dt / l0^2 must stay well under 0.1 (0.01 at
    nu_f = 1e-3 m^2/s, dt = 1e-3 s, l0 = 0.01 m); the viscous time-step limit
    (0.2 l0^2 / nu) takes nu_f with water's nu.

    Usage (system/mpsSchemes)
        velocityFilter:
          type: leastSquaresLaplacian
          viscosity: 1e-3       # nu_f [m^2/s]
          conditionLimit: 0.2   # the fit's, as the Laplacian model's
          walls: none           # none | slip | zeroGradient: the walls in the fit (above)
          power: 1              # 1: nu_f lap u; 2: -nu_f l0^2 lap lap u (above)
\*---------------------------------------------------------------------------*/
#pragma once

#include "operators/laplacian/leastSquares/leastSquares.H"
#include "regularisation/velocityFilter/velocityFilter.H"

namespace mps::velocityFilters
{

class leastSquaresLaplacian : public velocityFilter
{
public:
    //- The `walls` entry
    enum class wallTreatment
    {
        none,
        slip,
        zeroGradient
    };

    leastSquaresLaplacian(const dictionary& dict, const kernel::discretisation& disc);

    void velocityChange(const particles& p, const neighbourList& list, scalar dt,
                        std::vector<vector>& du) const override;

    scalar viscosity() const override { return viscosity_; }
    std::string description() const override;
    //- The bi-Laplacian exchanges its first Laplacian, but has not been run against a serial run
    bool distributed() const override { return power_ == 1; }

private:
    //- du_i / (dt nu_f) with the walls in the fit at the mirrored velocity
    void slipWallSum(const particles& p, const neighbourList& list, std::vector<vector>& sum,
                     std::vector<std::uint8_t>& fitted) const;

    //- <lap u> into lapU, and which particles the fit gave it (the rest zero)
    void laplacian(const particles& p, const neighbourList& list, std::vector<vector>& lapU,
                   std::vector<std::uint8_t>& fitted) const;

    scalar viscosity_;
    laplacianModels::leastSquaresFit fit_;
    wallTreatment walls_;
    //- 1: the Laplacian; 2: the Laplacian of the Laplacian
    int power_;
    //- l0^2, the bi-Laplacian's length squared [m^2]
    scalar scale2_;
};

} // namespace mps::velocityFilters
