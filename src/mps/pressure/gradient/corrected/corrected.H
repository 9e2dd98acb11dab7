/*---------------------------------------------------------------------------*\
Class
    mps::pressureGradients::corrected

Description
    The corrected gradient of Khayyer & Gotoh (2011, J. Comput. Phys. 230,
    doi:10.1016/j.jcp.2011.01.009): the plain difference form multiplied by
    the inverse of the stencil's moment matrix,

        <grad p>_i = C_i sum_j (p_j - p_i) r_ij w_ij / |r_ij|^2,
        C_i = [ sum_j w_ij r_ij r_ij^T / |r_ij|^2 ]^-1

    over the neighbours within the gradient radius that carry a pressure
    (fluid and wall). It is exact for any linear field on any stencil whose
    matrix is invertible, so it leaves no residual on a disordered or a
    truncated stencil (the other forms add a multiple of the pressure times
    the stencil's residual). On the full lattice C_i = (D/n0) I and it is
    the plain gradient.

    Where the stencil is nearly one-dimensional (a thin jet, a lone
    particle) the matrix is ill-conditioned: where its smaller eigenvalue is
    under `conditionLimit` times the lattice value n0/D, the particle takes
    the plain gradient instead.

    It keeps no particle from another: use it with a regularisation
    (shifting or collisions).

    Usage (system/mpsSchemes)
        gradient:
          type: corrected
          conditionLimit: 0.1    # [-], in (0, 1)
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/gradient/pressureGradient/pressureGradient.H"

namespace mps::pressureGradients
{

class corrected : public pressureGradient
{
public:
    corrected(const dictionary& dict, const kernel::discretisation& disc);

    void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
               std::vector<vector>& result) const override;
    bool distributed() const override { return true; }

private:
    //- Smallest eigenvalue of the moment matrix, over n0/D, that is still corrected [-]
    scalar conditionLimit_;
};

} // namespace mps::pressureGradients
