/*---------------------------------------------------------------------------*\
Class
    mps::waveMakers::flap

Description
    A flap paddle hinged on the bed: it rotates about the hinge by theta(t),
    tan theta = X(t) / h (positive: the top moves towards +x), X(t) as for
    the piston with the stroke S at the still-water level from the flap
    transfer function 4 sinh kh / kh (kh sinh kh - cosh kh + 1) /
    (sinh 2kh + 2kh).

    Usage (constant/waveProperties)
        waveMaker:
          type: flap
          paddle: paddle         # wall region of system/particleDict
          waveHeight: 0.05       # H [m]
          wavePeriod: 1.2        # T [s]
          waterDepth: 0.3        # h [m]
          rampTime: 2.4          # [s], default 2 T
          # waves: {type: irregular, ...}   # an irregular sea instead (irregularSea)
          hinge: [0, 0]          # [m], on the bed
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/waveMaker/waveMaker/waveMaker.H"

namespace mps::waveMakers
{

class flap : public waveMaker
{
public:
    flap(const dictionary& dict, const context& c);

    vector position(const vector& x0, scalar t) const override;
    vector velocity(const vector& x0, scalar t) const override;

protected:
    vector restPosition(const vector& x, scalar t) const override;

private:
    //- theta(t) and its rate
    scalar angle(scalar t) const;
    scalar angleRate(scalar t) const;

    vector hinge_;
    //- h [m]
    scalar depth_ = 0.0;
};

} // namespace mps::waveMakers
