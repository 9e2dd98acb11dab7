#include "mpsSolver.H"

#include "core/parallel.H"

#include <algorithm>
#include <cmath>

using namespace mps;

void mpsSolver::predictor()
{
    // r* = r + dt u*, unless the pressure step is taken on the start-of-step positions.
    const bool predicted = projection_->onPredictedPositions();
    if (waveMaker_)
    {
        phaseTimers::scope timer(timers_, phaseTimers::waveMaker);
        // The paddle goes where its motion has it at the end of the step (where n* sees it; on the
        // start-of-step positions it is dt U ahead of the water, about 0.01 l0).
        waveMaker_->move(particles_, time_);
    }
    {
        phaseTimers::scope timer(timers_, phaseTimers::explicitTerms);
        stepStartVelocity_ = particles_.velocity;
        // u* = u + dt (nu lap u + g), r* = r + dt u*  (paper eq. 1 without the pressure term)
        std::vector<vector> lapU;
        if (props_.nu > 0.0)
        {
            laplacian_->apply(particles_, list_, particles_.velocity, lapU);
        }
        const scalar dt = deltaT_;
        // With absorption r* moves after it, in its own pass.
        const bool predict = predicted && !absorption_;
        // The filter's change, from the start-of-step velocities, and the kinetic energy it puts in
        // (counted as if it acted before gravity, viscosity and surface tension)
        std::vector<vector> filterChange;
        stepFilterEnergy_ = 0.0;
        if (velocityFilter_)
        {
            velocityFilter_->velocityChange(particles_, list_, dt, filterChange);
            scalar change = 0.0;
            for (std::size_t i = 0; i < particles_.owned(); ++i)
                change += filterChange[i].dot(particles_.velocity[i] + 0.5 * filterChange[i]);
            stepFilterEnergy_ = comm().sum(change) * props_.rho * std::pow(disc_.l0, nDim);
        }
        const std::vector<vector>* tension = surfaceTension_ ? &surfaceTension_->acceleration(particles_) : nullptr;
        forEachParticle(particles_.size(),
                        [&](std::size_t i)
                        {
                            if (particles_.type[i] != particleType::fluid) return;
                            vector a = props_.g;
                            if (!lapU.empty()) a += props_.nu * lapU[i];
                            if (tension) a += (*tension)[i];
                            particles_.velocity[i] += dt * a;
                            if (!filterChange.empty()) particles_.velocity[i] += filterChange[i];
                            if (predict) particles_.position[i] += dt * particles_.velocity[i];
                        });
    }
    // The regularisation and the pressure step read the copies' u* and r*
    if (!absorption_) updateHalo();
    if (absorption_)
    {
        // A pass of its own, so that its cost shows; u* is corrected before r* moves with it.
        phaseTimers::scope timer(timers_, phaseTimers::absorption);
        absorption_->apply(particles_, deltaT_);
        const scalar dt = deltaT_;
        if (predicted)
            forEachParticle(particles_.size(),
                            [&](std::size_t i)
                            {
                                if (particles_.type[i] == particleType::fluid)
                                    particles_.position[i] += dt * particles_.velocity[i];
                            });
    }
    if (absorption_) updateHalo();
    if (regularisation_)
    {
        phaseTimers::scope timer(timers_, phaseTimers::explicitTerms);
        const auto change = regularisation_->apply(particles_, nearList(), deltaT_, predicted);
        const scalar particleMass = props_.rho * std::pow(disc_.l0, nDim);
        std::vector<double> sums{change.kineticEnergyChange, -props_.g.dot(change.displacement)};
        comm().sum(sums);
        stepRegularisationEnergy_ = {sums[0] * particleMass, sums[1] * particleMass};
        updateHalo();
    }
}
