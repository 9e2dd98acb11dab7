/*---------------------------------------------------------------------------*\
Class
    mps::ppeSource

Description
    The source of the pressure Poisson equation, the family of
    `pressurePoisson.source` in system/mpsSchemes: the right-hand side b_i of

        -<lap p>_i + (alpha rho / dt^2) p_i = b_i

    for a particle that is not on the free surface, from the predicted state
    (positions r*, velocities u*, number density n*). A source that needs
    more than n* computes it in prepare(), once a step.

    Usage (system/mpsSchemes)
        pressurePoisson:
          source: numberDensity   # a registered source (mpsOvertoppingFoam -listModels)
          ...                     # the entries of the source
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "kernel/discretisation.H"

#include <memory>
#include <string>
#include <vector>

namespace mps
{

class neighbourList;

class ppeSource
{
public:
    static constexpr const char* familyName = "PPE source";
    //- Constructors by name: (the pressurePoisson dictionary, the radii and lattice constants)
    using table = runTimeSelectionTable<ppeSource, const dictionary&, const kernel::discretisation&>;

    //- The source of pressurePoisson.source (default numberDensity), dict being the pressurePoisson entry
    static std::unique_ptr<ppeSource> New(const dictionary& dict, const kernel::discretisation& disc);

    explicit ppeSource(const kernel::discretisation& disc) : n0_(disc.numberDensity.n0) {}
    virtual ~ppeSource() = default;

    //- Once a step, before value(): p at r* with u*, the list reaching the number-density and
    //  gradient radii
    virtual void prepare(const particles&, const neighbourList&) {}

    //- b_i of particle i [kg/(m^3 s^2)]
    virtual scalar value(const particles& p, std::size_t i, scalar rho, scalar dt) const = 0;

    //- Does water enclosed with no free surface stay at rest under this source? (The solver
    //  warns when it meets such water under one that does not.)
    virtual bool keepsEnclosedWaterAtRest() const { return true; }

    //- Does the source see u* (a velocity divergence)? Only such a source can drive a pressure
    //  step on the start-of-step positions, where n* holds nothing of u*.
    virtual bool usesVelocity() const { return false; }

    //- Written and tested for a run over several MPI ranks (doc/developerGuide.md)
    virtual bool distributed() const { return false; }

    //- The velocity divergence this source is built on, of the velocities u [1/s] (the
    //  projection's defect correction measures with it what the corrected velocities leave);
    //  only a source that usesVelocity() has one
    virtual void velocityDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                                    std::vector<scalar>& result) const;

protected:
    //- (n*_i - n0) / n0
    scalar densityError(const particles& p, std::size_t i) const { return (p.numberDensity[i] - n0_) / n0_; }

    //- n0 of the number-density radius [-]
    scalar n0_;
};

} // namespace mps
