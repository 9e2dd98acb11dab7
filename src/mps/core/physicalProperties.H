/*---------------------------------------------------------------------------*\
Description
    The fluid and the field it moves in: constant/transportProperties and
    constant/g (read by io/readPhysicalProperties.H).

    Usage
        # constant/transportProperties
        rho: 1000        # density [kg/m^3]
        nu: 1e-6         # kinematic (eddy) viscosity [m^2/s]
        sigma: 0.0728    # surface-tension coefficient [N/m], optional

        # constant/g
        value: [0, -9.81]   # [m/s^2]
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

namespace mps
{

struct physicalProperties
{
    //- Density [kg/m^3]
    scalar rho = 1000.0;
    //- Kinematic viscosity [m^2/s]
    scalar nu = 1e-6;
    //- Surface-tension coefficient [N/m] (optional, 0 when absent)
    scalar sigma = 0.0;
    //- Gravity [m/s^2]
    vector g = vector::Zero();
};

} // namespace mps
