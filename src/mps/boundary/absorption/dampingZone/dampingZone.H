/*---------------------------------------------------------------------------*\
Class
    mps::absorptions::dampingZone

Description
    Absorption at the far end of a flume: between x = start and x = end the
    fluid velocity is relaxed towards zero,

        du/dt = -strength f(s) u,   f(s) = sin^2(pi s / 2),   s = (x - start)/(end - start),

    integrated implicitly (u <- u / (1 + dt strength f)), so that no strength
    and no time step can make it unstable. f rises smoothly from 0, so the
    zone reflects little of an incoming wave; a zone one to two wavelengths
    long with strength of a few wave frequencies absorbs most of it.

    Usage (constant/waveProperties)
        absorption:
          type: dampingZone
          start: 5.0        # [m] where damping begins
          end: 7.0          # [m] where it is full (damping goes on beyond)
          strength: 10      # [1/s]
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/absorption/absorption/absorption.H"

namespace mps::absorptions
{

class dampingZone : public absorption
{
public:
    explicit dampingZone(const dictionary& dict);
    dampingZone(scalar start, scalar end, scalar strength) : start_(start), end_(end), strength_(strength) {}

    //- u <- factor(x, dt) u for every fluid particle
    void apply(particles& p, scalar dt) const override;

    //- Relative damping rate at x [-], 0 before the zone and 1 at its end and beyond
    scalar profile(scalar x) const;

    //- What the velocity at x is multiplied by over a step dt
    scalar factor(scalar x, scalar dt) const { return 1.0 / (1.0 + dt * strength_ * profile(x)); }

    std::string description() const override;
    void checkAgainstTheWater(scalar waterStart, scalar waterEnd) const override;

private:
    scalar start_, end_, strength_;
    //- Where `start` is written, for a message
    std::string whereStart_;
};

} // namespace mps::absorptions
