/*---------------------------------------------------------------------------*\
Class
    mps::pressureGradients::pairSum

Description
    The momentum-conserving pair form of the gradient, q_ij = p_i + p_j:

        <grad p>_i = (D/n0) sum_{j != i} (p_i + p_j) r_ij w_ij / |r_ij|^2

    The force of the pair on i is the opposite of its force on j, so the
    pressure forces of the particles sum to zero on any arrangement (the
    other forms do not). Being p_j - p_i + 2 p_i, it adds 2 p_i times the
    stencil's residual (D/n0) sum_j r_ij w_ij / |r_ij|^2 to the plain gradient:
    nothing on a full lattice, more the deeper a particle lies on a truncated
    or disordered stencil.

    Usage (system/mpsSchemes)
        gradient:
          type: pairSum
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/gradient/pressureGradient/pressureGradient.H"

namespace mps::pressureGradients
{

class pairSum : public pressureGradient
{
public:
    pairSum(const dictionary& dict, const kernel::discretisation& disc);

    void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
               std::vector<vector>& result) const override;
    bool distributed() const override { return true; }
};

} // namespace mps::pressureGradients
