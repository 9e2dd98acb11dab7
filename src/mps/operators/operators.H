/*---------------------------------------------------------------------------*\
Description
    The MPS particle operators that have one form (Koshizuka & Oka 1996,
    doi:10.13182/NSE96-A24205), each a per-particle kernel over the neighbour
    list:

        n_i       = sum_{j != i} w(|r_ij|)
        <div u>_i = (D/n0) sum_{j != i} (u_j - u_i).r_ij w_ij / |r_ij|^2

    and the moment-matrix correction of Khayyer & Gotoh (2011), which makes
    a stencil's sum exact for linear fields (momentCorrected), with the
    corrected divergence built on it.

    The operators a case chooses are model families of their own: the
    Laplacian (operators/laplacian) and the pressure gradient
    (pressure/gradient).

    Dummy particles take part in the number density only; the divergence
    sums over fluid and wall neighbours. Results are computed for every
    non-dummy particle.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"

#include <Eigen/Dense>

namespace mps::operators
{

//- Number density of every particle with radius re
void numberDensity(const particles& p, const neighbourList& list, scalar re, std::vector<scalar>& n);

//- Divergence of a vector field, <div u>_i = (D/n0) sum_j (u_j - u_i).r_ij w_ij / |r_ij|^2
void divergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re, scalar n0,
                std::vector<scalar>& result);

//- D x D matrices (the moment matrix of a stencil, a velocity gradient)
using tensor = Eigen::Matrix<scalar, nDim, nDim>;

//- A stencil's sum corrected by its moment matrix M_i = sum_j w_ij r_ij r_ij^T / |r_ij|^2
//  (Khayyer & Gotoh 2011): M_i^-1 sum, or (D/n0) sum (the uncorrected MPS form, the same on the
//  full lattice) where the smaller eigenvalue of M_i is under conditionLimit n0/D (a stencil
//  close to a line, a lone particle). Sum: a vector or a D x D matrix.
template <class Sum> Sum momentCorrected(const tensor& moment, const Sum& sum, scalar n0, scalar conditionLimit)
{
    Eigen::SelfAdjointEigenSolver<tensor> eigen;
    eigen.computeDirect(moment, Eigen::EigenvaluesOnly);
    const scalar latticeMoment = n0 / nDim;
    if (eigen.eigenvalues()(0) >= conditionLimit * latticeMoment) return moment.ldlt().solve(sum);
    return sum / latticeMoment;
}

//- The corrected divergence, exact for any linear u on a stencil whose moment matrix
//  M_i = sum_j w_ij r_ij r_ij^T / |r_ij|^2 is invertible (the divergence of the corrected
//  gradient, Khayyer & Gotoh 2011): <div u>_i = trace(M_i^-1 sum_j w_ij (u_j - u_i) r_ij^T / |r_ij|^2);
//  the uncorrected form where the smaller eigenvalue of M_i is under conditionLimit n0/D
void correctedDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                         scalar n0, scalar conditionLimit, std::vector<scalar>& result);

//- The corrected gradient of u at particle i, G_ab = du_a/dx_b, exact for any linear u on a stencil
//  whose moment matrix is invertible (the uncorrected form where it is not, as above)
tensor correctedGradient(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                         scalar n0, scalar conditionLimit, std::size_t i);

//- Divergence as the rate of change of the number density (Khayyer & Gotoh 2009,
//  doi:10.1016/j.coastaleng.2008.10.004): <div u>_i = -(1/n0) Dn_i/Dt
//  = (1/n0) sum_{j != i, r_ij < re} re (u_j - u_i).r_ij / |r_ij|^3, exact for w = re/r - 1,
//  over every neighbour (dummies too, as in n_i)
void numberDensityRateDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                                 scalar n0, std::vector<scalar>& result);

} // namespace mps::operators
