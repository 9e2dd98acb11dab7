/*---------------------------------------------------------------------------*\
Class
    mps::velocityFilter

Description
    A filter of the fluid velocity against particle-scale noise, the family of
    `velocityFilter.type` in system/mpsSchemes: a velocity change of each
    fluid particle in the explicit predictor, added to u* with gravity and
    viscosity. `none` (the default) changes nothing.

    Usage (system/mpsSchemes)
        velocityFilter:
          type: leastSquaresLaplacian   # none | a registered model (mpsOvertoppingFoam -listModels)
          ...                           # the entries of the model
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "kernel/discretisation.H"
#include "parallel/haloExchanges.H"

#include <memory>
#include <string>
#include <vector>

namespace mps
{

class neighbourList;

//- A model whose stencil reads values it computed at neighbours exchanges them (haloExchanges)
class velocityFilter : public parallel::haloExchanges
{
public:
    static constexpr const char* familyName = "velocity filter";
    //- Constructors by name: (the velocityFilter dictionary, the radii and lattice constants)
    using table = runTimeSelectionTable<velocityFilter, const dictionary&, const kernel::discretisation&>;

    //- The model of the `velocityFilter` entry of system/mpsSchemes (default none); null for none
    static std::unique_ptr<velocityFilter> New(const dictionary& schemes, const kernel::discretisation& disc);

    virtual ~velocityFilter() = default;

    //- The change of the velocity of every particle over dt into du (zero but for the fluid
    //  particles the filter acts on), from the velocities as they are; the list reaches the
    //  Laplacian radius
    virtual void velocityChange(const particles& p, const neighbourList& list, scalar dt,
                                std::vector<vector>& du) const = 0;

    //- The viscosity the filter acts with [m^2/s] (the viscous time-step limit takes it)
    virtual scalar viscosity() const = 0;

    virtual std::string description() const = 0;
    //- Written and tested for a run over several MPI ranks (doc/developerGuide.md)
    virtual bool distributed() const { return false; }
};

} // namespace mps
