/*---------------------------------------------------------------------------*\
Class
    mps::pressureGradients::minimumPressure

Description
    The gradient of Koshizuka, Nobe & Oka (1998), q_ij = p_j - p_hat_i, p_hat_i
    the least pressure of i and its non-dummy neighbours within the gradient
    radius: every pair force pushes the particles apart, which keeps them
    from clustering. The usual stable default of MPS; on a disordered stencil
    it adds (p_i - p_hat_i) times the stencil's residual to the gradient.

    Usage (system/mpsSchemes)
        gradient:
          type: minimumPressure
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/gradient/pressureGradient/pressureGradient.H"

namespace mps::pressureGradients
{

class minimumPressure : public pressureGradient
{
public:
    minimumPressure(const dictionary& dict, const kernel::discretisation& disc);

    void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
               std::vector<vector>& result) const override;
    bool distributed() const override { return true; }
};

} // namespace mps::pressureGradients
