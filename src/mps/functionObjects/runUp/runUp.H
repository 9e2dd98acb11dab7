/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::runUp

Description
    The run-up on a wall or slope: the highest point of the water on a named
    wall region of system/particleDict that is connected to the body of water,
    as a laboratory reads it off the wall (a lone spray particle, or a drop
    that has come off the sheet, is not run-up).

    The body of water is the largest cluster of fluid particles, two fluid
    particles being connected when they are closer than `gap` (default
    1.5 l0). A fluid particle of that cluster is on the wall when a wall
    particle of the region is within `distance` (default 1.5 l0) of it. The
    run-up elevation is the top of the highest such particle, y + l0/2.

    Columns: Time [s], the run-up elevation y [m] and the x [m] where it is
    (NaN while no water touches the region). The run summary gives the
    highest elevation and its time.

    Usage (system/controlDict, functions)
        runUp:
          type: runUp
          wall: wall             # a wall region of system/particleDict
          distance: 1.5          # [l0], optional
          gap: 1.5               # [l0], optional
          writeControl: runTime
          writeInterval: 0.01
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

#include <limits>
#include <string>

namespace mps::functionObjects
{

class runUp : public functionObject
{
public:
    runUp(const std::string& name, const dictionary& d, const functionObjectContext& context);

    struct point
    {
        scalar x = std::numeric_limits<scalar>::quiet_NaN();
        scalar y = std::numeric_limits<scalar>::quiet_NaN();
    };
    //- The run-up on the wall particles of region `region` (NaN where no water touches it)
    static point measure(const particles& p, int region, scalar l0, scalar distance, scalar gap);

    std::string summary() const override;

protected:
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    std::string wall_;
    //- Where the `wall` entry is, for an error found when the particles are known
    std::string wallLocation_;
    scalar l0_, distance_, gap_;
    int region_ = -1;
    scalar highest_ = -std::numeric_limits<scalar>::infinity(), highestTime_ = 0.0;
};

} // namespace mps::functionObjects
