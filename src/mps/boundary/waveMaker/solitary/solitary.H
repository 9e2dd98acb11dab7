/*---------------------------------------------------------------------------*\
Class
    mps::waveMakers::solitary

Description
    A piston that makes one solitary wave of height H in depth h by Goring's
    (1978) paddle motion:

        dX/dt = c eta(X, t) / (h + eta(X, t)),
        eta = H sech^2(kappa (c t - X) - 3.8),
        kappa = sqrt(3H / 4h^3),  c = sqrt(g (h + H)),

    integrated by RK4 and interpolated by cubic Hermite (solitarySignal);
    the total stroke is about sqrt(16 H h / 3).

    Usage (constant/waveProperties)
        waveMaker:
          type: solitary
          paddle: paddle         # wall region of system/particleDict
          waveHeight: 0.05       # H [m]
          waterDepth: 0.3        # h [m]
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/waveMaker/piston/piston.H"

#include <vector>

namespace mps
{

//- Goring's solitary-wave paddle motion, tabulated by RK4 and interpolated by cubic Hermite
class solitarySignal : public paddleSignal
{
public:
    solitarySignal(scalar waveHeight, scalar depth, scalar g);
    scalar value(scalar t) const override;
    scalar rate(scalar t) const override;
    //- Time after which the paddle stands still [s]
    scalar duration() const { return dt_ * (x_.size() - 1); }
    //- Rate of the ODE at displacement X and time t
    scalar odeRate(scalar X, scalar t) const;

private:
    scalar H_, h_, c_, kappa_, dt_;
    std::vector<scalar> x_, v_;
};

} // namespace mps

namespace mps::waveMakers
{

class solitary : public piston
{
public:
    solitary(const dictionary& dict, const context& c);
};

} // namespace mps::waveMakers
