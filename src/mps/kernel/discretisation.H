/*---------------------------------------------------------------------------*\
Class
    mps::kernel::discretisation

Description
    The effective radii of the MPS operators and their lattice constants,
    read from the `radii` entry of system/mpsSchemes (in units of l0):

    Usage
        radii:
          numberDensity: 2.1   # number density, source term, free surface [l0]
          gradient: 2.1        # pressure gradient [l0]
          laplacian: 3.1       # viscosity and PPE Laplacian [l0]
\*---------------------------------------------------------------------------*/
#pragma once

#include "kernel/weight.H"

namespace mps
{
class dictionary;
}

namespace mps::kernel
{

struct discretisation
{
    //- Initial particle spacing [m]
    scalar l0 = 0.0;
    //- Effective radii [m]
    scalar reNumberDensity = 0.0;
    scalar reGradient = 0.0;
    scalar reLaplacian = 0.0;
    //- Lattice constants for each radius
    latticeConstants numberDensity{};
    latticeConstants gradient{};
    latticeConstants laplacian{};

    discretisation() = default;
    //- Radii in units of l0
    discretisation(scalar spacing, scalar numberDensityRadius, scalar gradientRadius, scalar laplacianRadius);

    //- Read the `radii` sub-dictionary of system/mpsSchemes
    static discretisation read(const dictionary& schemes, scalar spacing);

    scalar largestRadius() const;
};

} // namespace mps::kernel
