/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::pressureProbes

Description
    Pressure at given points, typically on the face of a wall: the
    kernel-weighted (Shepard) mean of the pressure of the fluid and wall
    particles within the gradient radius, w = re/r - 1. Dummy particles
    carry no pressure and are left out. NaN where no such particle is near.

    With a sensor, each point is the centre of a pressure transducer's
    face: the pressure is the mean of that interpolation over the face, a
    segment of the given diameter along the wall (sampled at the
    midpoints of parts l0/4 long or shorter), as the transducer averages it. A single particle's pressure
    spikes at an impact by far more than a 90 mm sensor reads.

    Columns: Time [s], then the pressure [Pa] at each point.

    Usage (system/controlDict, functions)
        wallPressure:
          type: pressureProbes
          points: [[4.0, 0.05], [4.0, 0.15]]   # [m]
          sensor: {diameter: 0.09, tangent: [0, 1]}   # optional: the face [m], along the wall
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
    //- The mean over the sensor's face centred at x (the point itself without a sensor)
    scalar sampleFace(const particles& p, const vector& x) const;

    std::vector<vector> points_;
    scalar radius_;
    //- Offsets from a point to the sample points of its face (one zero offset without a sensor)
    std::vector<vector> faceOffsets_;
};

} // namespace mps::functionObjects
