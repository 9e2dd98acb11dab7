/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::pressureProbes

Description
    Pressure at given points, typically on the face of a wall: the
    kernel-weighted (Shepard) mean of the pressure of the fluid and wall
    particles within the gradient radius, w = re/r - 1. Dummy particles
    carry no pressure and are left out. NaN where no such particle is near.

    Columns: Time [s], then the pressure [Pa] at each point.

    Usage (system/controlDict, functions)
        wallPressure:
          type: pressureProbes
          points: [[4.0, 0.05], [4.0, 0.15]]   # [m]
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

#include <vector>

namespace mps::functionObjects
{

class pressureProbes : public functionObject
{
public:
    pressureProbes(const std::string& name, const dictionary& d, const functionObjectContext& context);

    //- Interpolated pressure at x [Pa]
    static scalar sample(const particles& p, const vector& x, scalar radius,
                         const parallel::communicator& comm = parallel::communicator::self());

    bool distributed() const override { return true; }

protected:
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    std::vector<vector> points_;
    scalar radius_;
};

} // namespace mps::functionObjects
