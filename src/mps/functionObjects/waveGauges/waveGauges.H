/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::waveGauges

Description
    Free-surface height at given x positions, like a row of resistance gauges,
    from the volume of water over the bed (as OpenFOAM's interfaceHeight
    integrates the phase fraction along a line): each fluid particle carries
    l0^2 per unit width, spread over x by a hat kernel of half-width 2 l0, so

        y_s = y_bed + sum_i l0^2 K(x_i - x),   K(d) = (1 - |d|/(2 l0)) / (2 l0),

    with y_bed half a spacing below the lowest fluid particle within 2 l0.
    Unlike the highest particle, this does not jump when a single surface
    particle rises a spacing, which standard MPS does all the time. Air
    trapped under a breaking wave lowers it, drops above raise it. NaN where
    no water is at the gauge.

    Columns: Time [s], then the surface height y [m] at each gauge.

    Usage (system/controlDict, functions)
        gauges:
          type: waveGauges
          x: [1.0, 2.5, 3.9]       # [m]
          writeControl: runTime
          writeInterval: 0.01
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

#include <vector>

namespace mps::functionObjects
{

class waveGauges : public functionObject
{
public:
    waveGauges(const std::string& name, const dictionary& d, const functionObjectContext& context);

    //- Surface height at x [m] (NaN without water there), over the ranks of comm (each its own
    //  particles; collective)
    static scalar surfaceHeight(const particles& p, scalar x, scalar l0,
                                const parallel::communicator& comm = parallel::communicator::self());

    //- The water over the bed at x [m]: sum l0^2 K(x_i - x), the column without the bed's level
    //  (0 without water there). Over a bed that does not move this is what changes with the
    //  surface; the lowest particle, from which surfaceHeight takes the bed, moves in the corner of a
    //  moving paddle.
    static scalar waterColumn(const particles& p, scalar x, scalar l0,
                              const parallel::communicator& comm = parallel::communicator::self());

    bool distributed() const override { return true; }

protected:
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    std::vector<double> x_;
    scalar l0_;
    //- The gauges dry at the first row have been named in the log
    bool dryReported_ = false;
};

} // namespace mps::functionObjects
