/*---------------------------------------------------------------------------*\
Description
    Linear wave theory a wave maker needs: the dispersion relation
    omega^2 = g k tanh(k h) and the Biesel transfer functions H/S of a piston
    and of a flap hinged at the bed (S the full stroke, at the still-water
    level for the flap).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

namespace mps::waveTheory
{

//- Wave number k [1/m] of a wave of period T [s] in depth h [m] (Newton on the dispersion relation)
scalar waveNumber(scalar period, scalar depth, scalar g);

//- H/S of a piston wave maker at relative depth kh
scalar pistonTransfer(scalar kh);

//- H/S of a flap hinged at the bed at relative depth kh (S: stroke at the still-water level)
scalar flapTransfer(scalar kh);

} // namespace mps::waveTheory
