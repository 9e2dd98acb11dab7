/*---------------------------------------------------------------------------*\
Class
    mps::paddleSignal

Description
    A scalar signal of time and its rate that drives a paddle: the piston's
    displacement X(t), or the flap's X(t) at the still-water level. The
    regular signal of the piston and the flap is here, with the entries that
    make it (regularWave); the solitary and table signals are in their
    models' folders.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <memory>
#include <string>

namespace mps
{

class dictionary;

class paddleSignal
{
public:
    virtual ~paddleSignal() = default;
    virtual scalar value(scalar t) const = 0;
    virtual scalar rate(scalar t) const = 0;
};

//- S/2 sin(omega t) under a (1 - cos) ramp 0.5 (1 - cos(pi t / rampTime)) over rampTime
class regularSignal : public paddleSignal
{
public:
    regularSignal(scalar amplitude, scalar period, scalar rampTime);
    scalar value(scalar t) const override;
    scalar rate(scalar t) const override;

private:
    scalar amplitude_, omega_, rampTime_;
};

//- A regular wave as constant/waveProperties gives it, with the stroke S = H / (H/S) of a paddle
//  whose transfer function H/S(kh) is given
struct regularWave
{
    //- H [m], T [s], h [m], ramp [s]
    scalar height = 0.0, period = 0.0, depth = 0.0, rampTime = 0.0;
    //- k [1/m] from the dispersion relation, H/S, S [m]
    scalar waveNumber = 0.0, transfer = 0.0, stroke = 0.0;

    //- waveHeight, wavePeriod, waterDepth, rampTime (default 2 T) of the waveMaker entry
    static regularWave read(const dictionary& d, scalar g, scalar (*transferFunction)(scalar kh));

    //- "regular waves H = ..., T = ..., h = ...: L = ..., kh = ..., H/S = ..., stroke S = ..., ramp ..."
    std::string text() const;

    //- The paddle signal of this wave: S/2 sin(omega t) under the ramp
    std::unique_ptr<paddleSignal> signal() const;
};

//- A positive, finite number of the dictionary (an inputError otherwise)
scalar positiveEntry(const dictionary& d, const std::string& key);

} // namespace mps
