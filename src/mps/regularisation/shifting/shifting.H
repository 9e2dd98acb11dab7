/*---------------------------------------------------------------------------*\
Class
    mps::regularisations::shifting

Description
    Fickian particle shifting (Xu, Stansby & Laurence 2009; Lind, Xu, Stansby
    & Rogers 2012, doi:10.1016/j.jcp.2011.10.027) in MPS form: each fluid
    particle moves down the gradient of the particle concentration,

        dr_i = -D grad C_i,    grad C_i = (d/n0) sum_j r_ij w_ij / |r_ij|^2

    over all neighbours within `radius` (grad C is zero on the full lattice
    and points towards the denser side of a disordered stencil), so that the
    particles spread evenly. The diffusion D is

    - `diffusion: velocity`: A l0 |u_i| dt, proportional to the distance
      travelled in the step (Lind's scaling): it does not grow as deltaT
      shrinks, and leaves particles at rest where they are;
    - `diffusion: constant`: A l0^2 a step, as delta+-SPH's (Sun et al.
      2017) at a fixed Courant number: still water is kept ordered too, and
      the shift per second grows as deltaT shrinks.

    The shift is capped at `maxShift` l0 a step. By default it changes no
    velocity (the collisions of a `collision` entry do): a particle moved
    carries its velocity to where the flow's differs. With `correctVelocity:
    true` the velocity is corrected to the shifted position by a first-order
    Taylor expansion, u_i += (grad u)_i dr_i (Xu, Stansby & Laurence 2009;
    Lind et al. 2012), grad u by the corrected gradient over the fluid and
    wall particles within the radius.

    At the free surface grad C points into the water because the stencil is
    truncated, not because the particles are disordered. For the particles
    flagged free surface in the last pressure step, and their neighbours
    within the radius (nothing is shifted before the first pressure step,
    when no particle is flagged yet), `surface` is

    - `fixed`: no shift;
    - `tangential`: the part of the shift along the surface normal is taken
      out, n the mean grad C of the surface particles in range (Lind et al.;
      Khayyer, Gotoh & Shimizu 2017). Two surface particles one above the
      other are then kept apart by nothing: in the standing wave they
      clumped and the run blew up (doc/waves.md);
    - `inward`: only an outward part is taken out; a shift into the water is
      kept, so such a pair is pulled apart. It pumps: in still water it
      moved the surface down by 38 J/m in 6 s, the pressure step pushed it
      back up, and the flume's waves grew (doc/waves.md).

    With `tangential` or `inward`, where the surface particles in range do
    not agree on a normal (their mean grad C under half a flat surface's: a
    drop, a jet, spray), the shift is the bulk's, which parts a close pair.

    Next to a moving wall (a wall or dummy particle with a velocity: a
    paddle) nothing is shifted: the particles there are crowded and thinned
    by the wall's own motion, and a shift would add to its stroke.

    With a `collision` entry (the collision model's entries), collisions
    are applied first, on the positions as they are: shifting keeps the
    bulk ordered, the collisions keep close pairs at the surface and in
    violent flows apart.

    The passes read the positions as they were before them, so the result
    depends neither on the loop order nor on the number of threads.

    Usage (system/mpsSchemes)
        regularisation:
          type: shifting
          coefficient: 2      # A [-]
          diffusion: velocity # velocity | constant
          surface: fixed      # fixed | tangential | inward
          radius: 2.1         # [l0]
          maxShift: 0.1       # [l0] a step
          correctVelocity: false  # u_i += (grad u)_i dr_i
          collision: {distance: 0.85, restitution: 0.2}   # optional
\*---------------------------------------------------------------------------*/
#pragma once

#include "regularisation/particleRegularisation/particleRegularisation.H"

#include <memory>

namespace mps::regularisations
{

class shifting : public particleRegularisation
{
public:
    shifting(const dictionary& dict, scalar l0);

    correction apply(particles& p, const neighbourList& list, scalar dt, bool predicted) const override;

    scalar reach() const override { return radius_; }

    std::string description() const override;
    bool distributed() const override { return true; }

private:
    scalar l0_;
    //- A [-]
    scalar coefficient_;
    //- [m]
    scalar radius_;
    //- [m] a step
    scalar maxShift_;
    //- D = A l0^2 instead of A l0 |u| dt
    bool constantDiffusion_;
    //- u_i += (grad u)_i dr_i with the shift
    bool correctVelocity_;
    //- What the shift does at the free surface and within the radius of it
    enum class surfaceTreatment
    {
        fixed,
        tangential,
        inward
    } surface_;
    //- Collisions applied before the shift, if any
    std::unique_ptr<particleRegularisation> guard_;
    //- |grad C| of a particle of a flat surface of the lattice [1/m]
    scalar flatSurfaceGradient_;
    //- n0 of the radius [-]
    scalar n0_;
};

} // namespace mps::regularisations
