/*---------------------------------------------------------------------------*\
Class
    mps::ppeSources::mixed

Description
    The mixed source of Tanaka & Masunaga (2010, J. Comput. Phys. 229):
    the velocity divergence with a weak number-density term,

        b_i = -(1 - g) (rho / dt) <div u*>_i + g (rho / dt^2) (n*_i - n0) / n0,

    <div u*> the MPS divergence over the gradient radius (operators.H). g is the fraction of the
    number-density error the step corrects: either a constant (mixedWeight), so that the rate of
    the correction grows as the step shrinks, or dt / tau (mixedTimeScale tau), the same rate a
    second at any step (doc/waves.md).
    Keeps water enclosed with no free surface at rest (doc/stability.md);
    experimental elsewhere (doc/userGuide.md).

    Usage (system/mpsSchemes)
        pressurePoisson:
          source: mixed
          mixedWeight: 0.01    # g, in [0, 1]; or
          mixedTimeScale: 0.1  # tau [s]: g = min(dt / tau, 1)
          divergence: standard # standard | corrected (exact for linear u on truncated stencils)
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/source/ppeSource/ppeSource.H"

#include <algorithm>
#include <vector>

namespace mps::ppeSources
{

class mixed : public ppeSource
{
public:
    mixed(const dictionary& dict, const kernel::discretisation& disc);

    bool usesVelocity() const override { return true; }
    bool distributed() const override { return true; }
    void prepare(const particles& p, const neighbourList& list) override;
    void velocityDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                            std::vector<scalar>& result) const override;
    scalar value(const particles& p, std::size_t i, scalar rho, scalar dt) const override
    {
        const scalar g = weight(dt);
        return -(1.0 - g) * rho / dt * divergence_[i] + g * rho / (dt * dt) * densityError(p, i);
    }
    //- g of a step of dt
    scalar weight(scalar dt) const { return timeScale_ > 0.0 ? std::min(dt / timeScale_, scalar(1)) : weight_; }

private:
    //- g [-], when it is a constant
    scalar weight_;
    //- tau [s] of g = dt / tau; 0 when g is the constant
    scalar timeScale_;
    //- The corrected divergence (exact for linear u on any stencil) in place of the MPS one
    bool correctedDivergence_;
    scalar gradientRadius_;
    scalar gradientN0_;
    //- <div u*> of every particle [1/s]
    std::vector<scalar> divergence_;
};

} // namespace mps::ppeSources
