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
    With volumeTimeScale tau_V a second feedback acts on the mean number-density error of the
    interior fluid particles, the same at every particle,
        + g_V (rho / dt^2) <(n*_j - n0) / n0>,    g_V = min(dt / tau_V, 1):
    it holds the water's volume with a weak local feedback (a long mixedTimeScale), which a steep
    wave's strain does not work against (doc/steepWaves.md). Serial only so far (the mean is over
    the whole water).
    Keeps water enclosed with no free surface at rest (doc/stability.md);
    experimental elsewhere (doc/userGuide.md).

    Usage (system/mpsSchemes)
        pressurePoisson:
          source: mixed
          mixedWeight: 0.01    # g, in [0, 1]; or
          mixedTimeScale: 0.1  # tau [s]: g = min(dt / tau, 1)
          divergence: standard # standard | corrected (exact for linear u on truncated stencils)
          volumeTimeScale: 0.1 # tau_V [s], optional: the feedback on the mean density error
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
    bool distributed() const override { return volumeTimeScale_ == 0.0; }
    void prepare(const particles& p, const neighbourList& list) override;
    void velocityDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                            std::vector<scalar>& result) const override;
    scalar value(const particles& p, std::size_t i, scalar rho, scalar dt) const override
    {
        const scalar g = weight(dt);
        const scalar b = -(1.0 - g) * rho / dt * divergence_[i] + g * rho / (dt * dt) * densityError(p, i);
        if (volumeTimeScale_ == 0.0) return b;
        return b + std::min(dt / volumeTimeScale_, scalar(1)) * rho / (dt * dt) * meanDensityError_;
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
    //- tau_V [s] of the feedback on the mean density error; 0 without it
    scalar volumeTimeScale_;
    //- The mean (n* - n0) / n0 of the interior fluid particles
    scalar meanDensityError_ = 0.0;
};

} // namespace mps::ppeSources
