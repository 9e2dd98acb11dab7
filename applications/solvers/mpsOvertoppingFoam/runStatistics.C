#include "runStatistics.H"

void runStatistics::report(std::ostream& os, long steps, double simulated, std::size_t particles,
                           std::size_t fluidParticles, double wall, const mps::pressure::projection::statistics& solves,
                           const mps::phaseTimers& timers) const
{
    os << "Run summary: " << steps << " steps, " << particles << " particles, wall time " << wall << " s, "
       << (steps ? 1e3 * wall / steps : 0.0) << " ms/step, " << (steps ? 1e6 * wall / (double(steps) * particles) : 0.0)
       << " us/particle-step\n"
       << "Simulated: " << simulated << " s in " << wall << " s of wall time, "
       << (wall > 0.0 ? 3600.0 * simulated / wall : 0.0) << " simulated seconds per wall hour\n"
       << "PPE iterations: mean " << (steps ? double(solves.iterations) / steps : 0.0) << ", max "
       << solves.maxIterations << ", not converged in " << solves.notConverged << " step(s); neighbour lists built "
       << neighbourRebuilds << " times\n"
       << "Steps repeated with a shorter deltaT (acceleration limit): " << rejectedSteps << "\n"
       << "Fluid particles: " << fluidParticles << " at the end, " << removedParticles
       << " removed on leaving the domain\n"
       << "Kinetic energy put in by the particle regularisation over the run: " << regularisationEnergy.kinetic
       << " J/m (negative: taken out); potential energy: " << regularisationEnergy.potential << " J/m\n";
    if (filtered)
        os << "Kinetic energy put in by the velocity filter over the run: " << filterEnergy
           << " J/m (negative: taken out)\n";
    // Per particle: the peak above start-up, and the same without the code first run in the first
    // step (the solvers' libraries), which does not grow with the particles: the data.
    const std::size_t peak = mps::peakResidentBytes();
    const std::size_t aboveStartup = peak > startupResidentBytes_ ? peak - startupResidentBytes_ : 0;
    const std::size_t code = firstStepFileBytes_ > startupFileBytes_ ? firstStepFileBytes_ - startupFileBytes_ : 0;
    const std::size_t data = aboveStartup > code ? aboveStartup - code : 0;
    const double perParticle = particles ? 1.0 / double(particles) : 0.0;
    os << "Peak memory: " << peak / 1048576.0 << " MiB resident, " << aboveStartup / 1048576.0 << " MiB above the "
       << startupResidentBytes_ / 1048576.0 << " MiB of the libraries at start-up ("
       << double(aboveStartup) * perParticle << " bytes/particle); without the " << code / 1048576.0
       << " MiB of code first run in the first step, data: " << double(data) * perParticle << " bytes/particle\n";
    timers.report(os, steps, particles);
}
