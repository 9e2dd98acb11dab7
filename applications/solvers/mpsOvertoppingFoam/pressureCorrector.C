#include "mpsSolver.H"

#include <algorithm>
#include <iostream>
#include <sstream>

using namespace mps;

void mpsSolver::pressureCorrector()
{
    {
        phaseTimers::scope timer(timers_, phaseTimers::operators);
        operators::numberDensity(particles_, nearList(), disc_.reNumberDensity, particles_.numberDensity);
    }
    {
        phaseTimers::scope timer(timers_, phaseTimers::freeSurface);
        freeSurface_->markFreeSurface(particles_, disc_.numberDensity.n0);
    }

    pressure::poissonSystem system;
    {
        phaseTimers::scope timer(timers_, phaseTimers::assembly);
        std::vector<scalar> divergence;
        if (source_.type == pressure::sourceSettings::sourceType::mixed)
        {
            operators::divergence(particles_, nearList(), particles_.velocity, disc_.reGradient, disc_.gradient.n0,
                                  divergence);
        }
        else if (source_.type == pressure::sourceSettings::sourceType::higherOrder)
        {
            operators::numberDensityRateDivergence(particles_, nearList(), particles_.velocity, disc_.reNumberDensity,
                                                   disc_.numberDensity.n0, divergence);
        }
        system = pressure::assemble(particles_, list_, disc_, source_, props_.rho, deltaT_, &divergence,
                                    pressureSolver_->newEntryStorage());
    }

    // Warm start from the previous pressure.
    std::vector<scalar> p(system.size());
    for (std::size_t r = 0; r < system.size(); ++r)
        p[r] = system.dirichlet[r] ? 0.0 : particles_.pressure[system.particleOf[r]];
    pressure::solveResult result;
    try
    {
        result = pressureSolver_->solve(system, p);
    }
    catch (const std::runtime_error& e)
    {
        std::ostringstream os;
        os << "the pressure solve failed at time " << time_ << " (" << system.unknowns() << " unknowns): " << e.what();
        throw blowUp(os.str());
    }
    timers_.add(phaseTimers::preconditioner, result.setupSeconds);
    timers_.add(phaseTimers::solve, result.solveSeconds);

    std::fill(particles_.pressure.begin(), particles_.pressure.end(), 0.0);
    for (std::size_t r = 0; r < system.size(); ++r)
    {
        // Dirichlet rows are p = 0 exactly, not to the solver's tolerance.
        const scalar value = system.dirichlet[r] ? 0.0 : p[r];
        particles_.pressure[system.particleOf[r]] = source_.clipNegativePressure ? std::max(value, 0.0) : value;
    }

    ppeIterations_ += result.iterations;
    ppeMaxIterations_ = std::max(ppeMaxIterations_, result.iterations);
    std::cout << "Belos " << pressureSolver_->description()
              << ":  Solving for p, Initial residual = " << result.initialResidual
              << ", Final residual = " << result.finalResidual << ", No Iterations " << result.iterations;
    if (result.preconditionerAge > 0) std::cout << " (preconditioner of " << result.preconditionerAge << " steps ago)";
    if (result.preconditionerRebuilt) std::cout << " (kept preconditioner failed; built a new one)";
    std::cout << "\n";
    if (system.referencedClusters > 0)
    {
        std::cout << "    " << system.referencedClusters
                  << " cluster(s) without a free-surface particle: pressure referenced to p = 0 at one particle\n";
        if (source_.type == pressure::sourceSettings::sourceType::numberDensity && !warnedSealedCluster_)
        {
            // Measured: a tank sealed on every side gains kinetic energy without bound under this
            // source, and stays at rest under the mixed one (doc/stability.md).
            std::cout << "--> warning: water enclosed with no free surface is unstable under the number-density\n"
                         "    source of the PPE (its kinetic energy grows); set pressurePoisson.source: mixed in\n"
                         "    system/mpsSchemes (doc/stability.md). Said once.\n";
            warnedSealedCluster_ = true;
        }
    }
    if (!result.converged)
    {
        ++ppeNotConverged_;
        std::cout << "--> PPE not converged at time " << time_ << ": final residual " << result.finalResidual
                  << " > tolerance " << pressureSolver_->tolerance() << " after " << result.iterations
                  << " iterations (raise maxIter or change the preconditioner in system/mpsSolution)\n";
    }
}
