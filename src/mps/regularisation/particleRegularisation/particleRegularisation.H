/*---------------------------------------------------------------------------*\
Class
    mps::particleRegularisation

Description
    What keeps the particles from clustering or crossing, the family of
    `regularisation.type` in system/mpsSchemes: a correction of the
    velocities and positions of the fluid particles after the explicit
    predictor (u*, and r* unless the pressure step is on the start-of-step
    positions r^n), before the pressure step. `none` corrects nothing.

    Usage (system/mpsSchemes)
        regularisation:
          type: collision     # none | a registered model (mpsOvertoppingFoam -listModels)
          ...                 # the entries of the model

    With `type: none` the other entries are kept unread for when the model
    is switched on again.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "parallel/haloExchanges.H"

#include <memory>
#include <string>

namespace mps
{

class neighbourList;

class particleRegularisation : public parallel::haloExchanges
{
public:
    static constexpr const char* familyName = "particle regularisation";
    //- Constructors by name: (the regularisation dictionary, l0 [m])
    using table = runTimeSelectionTable<particleRegularisation, const dictionary&, scalar>;

    //- The model of the `regularisation` entry of system/mpsSchemes (default collision); null for none
    static std::unique_ptr<particleRegularisation> New(const dictionary& schemes, scalar l0);

    virtual ~particleRegularisation() = default;

    //- What one apply() did
    struct correction
    {
        //- Fluid particles corrected
        std::size_t particles = 0;
        //- Change of their kinetic energy per unit mass of one particle, sum_i (|u_i'|^2 - |u_i|^2) / 2
        //  [m^2/s^2]: negative where the model takes energy out (the solver's energy ledger)
        scalar kineticEnergyChange = 0.0;
        //- Sum of the position changes the model makes in the step, sum_i dr_i [m], the motion
        //  a velocity change dv_i brings within the step (dt dv_i) included: the change of the
        //  potential energy is -g . displacement per unit mass (the energy ledger)
        vector displacement = vector::Zero();
    };

    //- Correct the velocities and positions of the fluid particles over dt; the list reaches
    //  reach(). predicted: the positions are r* = r + dt u*, and move with a change of u*; else
    //  they are the start-of-step ones, which a change of u* does not move (the pressure step
    //  moves them with the whole velocity).
    virtual correction apply(particles& p, const neighbourList& list, scalar dt, bool predicted) const = 0;

    //- Distance the list handed to apply() must reach [m]
    virtual scalar reach() const = 0;

    virtual std::string description() const = 0;
    //- Written and tested for a run over several MPI ranks (doc/developerGuide.md)
    virtual bool distributed() const { return false; }
};

} // namespace mps
