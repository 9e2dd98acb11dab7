/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::sprayCriterion

Description
    Which surface particles are spray, the family of `freeSurface.spray` in
    system/mpsSchemes. Spray does not change the dynamics: it is an output
    field (`spray`), classified at write times at the written positions from
    the free-surface flags (delta0) of the step. `none` (the default)
    classifies nothing and writes no field.

    Usage (system/mpsSchemes)
        freeSurface:
          spray: auxiliaryCell24   # none | a registered criterion (mpsOvertoppingFoam -listModels)
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mps
{
class neighbourList;
}

namespace mps::freeSurface
{

class sprayCriterion
{
public:
    static constexpr const char* familyName = "spray criterion";
    //- Constructors by name: (the freeSurface dictionary, l0 [m])
    using table = runTimeSelectionTable<sprayCriterion, const dictionary&, scalar>;

    //- The criterion of freeSurface.spray, or null for none (the default)
    static std::unique_ptr<sprayCriterion> New(const dictionary& dict, scalar l0);

    virtual ~sprayCriterion() = default;

    //- The particle field of the spray flags
    static constexpr const char* sprayField = "spray";

    //- Add the particle field the spray flags go to
    void addFields(particles& p) const { p.addField<std::uint8_t>(sprayField); }

    //- The spray flags into spray, from p.freeSurface (delta0); the list must reach reach()
    virtual void markSpray(const particles& p, const neighbourList& list, std::vector<std::uint8_t>& spray) const = 0;

    //- Distance the list handed to markSpray must reach [m]
    virtual scalar reach() const = 0;

    virtual std::string description() const = 0;
};

} // namespace mps::freeSurface
