#include "mpsSolver.H"

#include "core/parallel.H"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace mps;

void mpsSolver::corrector()
{
    phaseTimers::scope timer(timers_, phaseTimers::correction);
    // u' = -(dt/rho) <grad p>,  u = u* + u',  r = r* + dt u'
    std::vector<vector> gradP;
    operators::gradient(particles_, nearList(), particles_.pressure, disc_.reGradient, disc_.gradient.n0, gradientForm_,
                        gradP);
    const scalar factor = -deltaT_ / props_.rho;
    forEachParticle(particles_.size(),
                    [&](std::size_t i)
                    {
                        if (particles_.type[i] != particleType::fluid) return;
                        const vector du = factor * gradP[i];
                        particles_.velocity[i] += du;
                        particles_.position[i] += deltaT_ * du;
                    });
    // The acceleration of this step, everything included, for the next step's limit.
    const std::size_t fastest =
        indexOfLargest(particles_.size(),
                       [&](std::size_t i)
                       {
                           if (particles_.type[i] != particleType::fluid)
                               return -std::numeric_limits<scalar>::infinity();
                           return (particles_.velocity[i] - stepStartVelocity_[i]).squaredNorm();
                       });
    scalar maxAcceleration2 = 0.0;
    if (fastest < particles_.size())
        maxAcceleration2 = (particles_.velocity[fastest] - stepStartVelocity_[fastest]).squaredNorm();
    if (maxAcceleration2 > 0.0) fastestAccelerated_ = particles_.id[fastest];
    maxAcceleration_ = std::sqrt(maxAcceleration2) / deltaT_;
}
