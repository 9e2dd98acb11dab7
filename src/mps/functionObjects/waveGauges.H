/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::waveGauges

Description
    Free-surface height at given x positions, like a row of resistance gauges.
    At each gauge the fluid particles within l0 of the vertical line are
    taken from the lowest upwards while no vertical gap exceeds 2 l0, so
    detached spray above the water does not count; the surface is the top
    of that column plus l0/2 (a particle's half spacing). Where no water is
    at a gauge the column is NaN.

    Columns: Time [s], then the surface height y [m] at each gauge.

    Usage (system/controlDict, functions)
        gauges:
          type: waveGauges
          x: [1.0, 2.5, 3.9]       # [m]
          writeControl: runTime
          writeInterval: 0.01
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject.H"

#include <vector>

namespace mps::functionObjects
{

class waveGauges : public functionObject
{
public:
    waveGauges(const std::string& name, const dictionary& d, const functionObjectContext& context);

    //- Surface height at x [m] (NaN without water there)
    static scalar surfaceHeight(const particles& p, scalar x, scalar l0);

protected:
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    std::vector<double> x_;
    scalar l0_;
};

} // namespace mps::functionObjects
