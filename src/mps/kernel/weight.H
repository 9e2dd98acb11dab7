/*---------------------------------------------------------------------------*\
Description
    The standard MPS weight function (Koshizuka & Oka 1996,
    doi:10.13182/NSE96-A24205) and the lattice constants n0 and lambda that
    the operators are normalised with.

        w(r) = re/r - 1   for 0 < r < re,   0 otherwise
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

namespace mps::kernel
{

//- Weight of a pair at distance r for the effective radius re
inline scalar weight(scalar r, scalar re) { return (r > 0.0 && r < re) ? re / r - 1.0 : 0.0; }

//- Reference values of a fully immersed particle on the initial lattice
struct latticeConstants
{
    //- Reference number density n0 = sum_j w(r_ij) [-]
    scalar n0;
    //- lambda = sum r^2 w / sum w [m^2]
    scalar lambda;
};

//- n0 and lambda on a square (2D) or cubic (3D) lattice of spacing l0,
//  the particle itself excluded.
latticeConstants computeLatticeConstants(scalar re, scalar l0, int dimension = nDim);

//- |sum_j r_ij w(r_ij) / |r_ij|^2| of a particle on the flat surface of a lattice (the half of
//  its stencil below it) [1/m]; times d/n0 it is the concentration gradient there
scalar flatSurfaceSum(scalar re, scalar l0, int dimension = nDim);

} // namespace mps::kernel
