/*---------------------------------------------------------------------------*\
Class
    mps::absorption

Description
    Absorption of the waves that reach the end of a flume, the family of
    `absorption.type` in constant/waveProperties: a correction of the
    predicted fluid velocities u* before the particles move with them.

    Usage (constant/waveProperties)
        absorption:
          type: dampingZone   # a registered model (mpsOvertoppingFoam -listModels)
          ...                 # the entries of the model
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"

#include <memory>
#include <string>

namespace mps
{

class absorption
{
public:
    static constexpr const char* familyName = "absorption";
    //- Constructors by name: (the absorption dictionary)
    using table = runTimeSelectionTable<absorption, const dictionary&>;

    //- The absorption of constant/waveProperties, or null when it has none
    static std::unique_ptr<absorption> New(const dictionary& waveProperties);

    virtual ~absorption() = default;

    //- Correct the velocities of the fluid particles over the step dt
    virtual void apply(particles& p, scalar dt) const = 0;

    virtual std::string description() const = 0;
    //- An input error if the model's place contradicts the water at the start, which spans
    //  x = waterStart to waterEnd (a zone beyond the water)
    virtual void checkAgainstTheWater(scalar /*waterStart*/, scalar /*waterEnd*/) const {}
};

} // namespace mps
