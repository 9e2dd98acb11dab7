/*---------------------------------------------------------------------------*\
Class
    mps::laplacianModels::leastSquares

Description
    The least-squares Laplacian (the quadratic fit of LSMPS, Tamai &
    Koshizuka 2014, doi:10.1007/s40571-014-0019-y): the pair coefficients
    that make <lap phi>_i = sum_j a_ij (phi_j - phi_i) exact for every
    quadratic phi on any stencil whose moment matrix is invertible. With the
    basis q(r) = (r_a / re, r_a r_b / re^2 for a <= b) and the weight
    w(r) = (1 - r/re)^2,

        M_i  = sum_j w_ij q(r_ij) q(r_ij)^T,
        a_ij = w_ij e^T M_i^-1 q(r_ij),

    e the vector that picks 2/re^2 times each r_a^2 / re^2 coefficient (the
    fit's second derivatives). Where the smallest eigenvalue of M_i is under
    conditionLimit times the lattice's (a stencil cut by the free surface or
    a wall to a half or less: the outermost layer of a block), or where the
    fit's coefficients sum to zero or less (a one-sided fit that would take
    the PPE row's positive diagonal away), the row keeps the standard
    coefficients.

    The coefficients are not symmetric (a_ij != a_ji) and some are negative:
    the PPE matrix is neither symmetric nor an M-matrix, so it takes GMRES or
    BiCGStab, not CG.

    Usage (system/mpsSchemes)
        laplacian:
          type: leastSquares
          conditionLimit: 0.2   # the standard coefficients below this share of the lattice's eigenvalue
\*---------------------------------------------------------------------------*/
#pragma once

#include "operators/laplacian/laplacianModel/laplacianModel.H"
#include "operators/laplacian/standard/standard.H"

namespace mps::laplacianModels
{

//- The least-squares fit of one particle's Laplacian coefficients (above), shared by the Laplacian
//  model and the velocity filter (regularisation/leastSquaresLaplacian)
class leastSquaresFit
{
public:
    //- re [m], l0 [m] (the lattice the condition limit refers to), conditionLimit in (0, 1)
    leastSquaresFit(scalar radius, scalar l0, scalar conditionLimit);

    //- a_ij of particle i for each of its neighbours, in list order, over the neighbours that carry
    //  a value (fluid particles, and wall particles when withWalls; of those, with `carries`, only
    //  the ones it flags) within the radius; false, with every a_ij zero, where the fit is
    //  ill-conditioned or its coefficients sum to zero or less
    bool coefficients(const particles& p, std::span<const std::int32_t> neighbours, std::size_t i, bool withWalls,
                      scalar* a, const std::vector<std::uint8_t>* carries = nullptr) const;

    scalar radius() const { return radius_; }

    //- The fit's weight w(r) = (1 - r/re)^2 of a neighbour at distance r (zero from re on)
    scalar weight(scalar r) const;

    //- The `conditionLimit` entry of a model's dictionary (default 0.2), checked to be in (0, 1)
    static scalar conditionLimitEntry(const dictionary& dict);

private:
    scalar radius_;
    scalar conditionLimit_;
    //- The smallest eigenvalue of M on the lattice
    scalar latticeEigenvalue_;
};

class leastSquares : public laplacianModel
{
public:
    leastSquares(const dictionary& dict, const kernel::discretisation& disc);

    void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
               std::vector<scalar>& result) const override;
    void apply(const particles& p, const neighbourList& list, const std::vector<vector>& phi,
               std::vector<vector>& result) const override;

    void pairCoefficients(const particles& p, std::span<const std::int32_t> neighbours, std::size_t i,
                          scalar* a) const override;

    bool symmetric() const override { return false; }
    scalar radius() const override { return fit_.radius(); }
    std::string description() const override { return "leastSquares"; }
    bool distributed() const override { return true; }

private:
    template <class Value>
    void sum(const particles& p, const neighbourList& list, const std::vector<Value>& phi,
             std::vector<Value>& result) const;

    leastSquaresFit fit_;
    //- The rows the fit does not take
    standard standard_;
};

} // namespace mps::laplacianModels
