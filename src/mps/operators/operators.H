/*---------------------------------------------------------------------------*\
Description
    The MPS particle operators (Koshizuka & Oka 1996, doi:10.13182/NSE96-A24205),
    each a per-particle kernel over the neighbour list:

        n_i          = sum_{j != i} w(|r_ij|)
        <grad phi>_i = (D/n0) sum_{j != i} (phi_j - phi_hat_i) r_ij w_ij / |r_ij|^2
        <lap phi>_i  = (2D/(lambda n0)) sum_{j != i} (phi_j - phi_i) w_ij
        <div u>_i    = (D/n0) sum_{j != i} (u_j - u_i).r_ij w_ij / |r_ij|^2

    phi_hat_i = phi_i (plain form) or the minimum of phi over i and its
    neighbours (minimum-pressure form, Koshizuka, Nobe & Oka 1998), which keeps
    the pressure force between particles repulsive. The momentum-conserving form
    (CMPS, Khayyer & Gotoh 2008, doi:10.1016/j.coastaleng.2007.10.001) sums
    (phi_i + phi_j) - (phi_hat_i + phi_hat_j) in place of phi_j - phi_hat_i, so
    that the pair forces are antisymmetric.

    Dummy particles take part in the number density only; the gradient and
    Laplacian sum over fluid and wall neighbours. Results are computed for
    every non-dummy particle.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"

namespace mps::operators
{

enum class gradientForm
{
    plain,
    minimumPressure
};

//- Number density of every particle with radius re
void numberDensity(const particles& p, const neighbourList& list, scalar re, std::vector<scalar>& n);

//- Gradient of a scalar field
void gradient(const particles& p, const neighbourList& list, const std::vector<scalar>& phi, scalar re, scalar n0,
              gradientForm form, std::vector<vector>& result);

//- Divergence of a vector field, <div u>_i = (D/n0) sum_j (u_j - u_i).r_ij w_ij / |r_ij|^2
void divergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re, scalar n0,
                std::vector<scalar>& result);

//- Divergence as the rate of change of the number density (Khayyer & Gotoh 2009,
//  doi:10.1016/j.coastaleng.2008.10.004): <div u>_i = -(1/n0) Dn_i/Dt
//  = (1/n0) sum_{j != i, r_ij < re} re (u_j - u_i).r_ij / |r_ij|^3, exact for w = re/r - 1,
//  over every neighbour (dummies too, as in n_i)
void numberDensityRateDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                                 scalar n0, std::vector<scalar>& result);

//- Laplacian of a scalar or vector field
template <class Value>
void laplacian(const particles& p, const neighbourList& list, const std::vector<Value>& phi, scalar re,
               const kernel::latticeConstants& lattice, std::vector<Value>& result);

} // namespace mps::operators
