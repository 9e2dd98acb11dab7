#include "pressure/projection/projection.H"

#include "core/blowUp.H"
#include "core/parallel.H"
#include "core/phaseTimers.H"
#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/laplacianModel/laplacianModel.H"
#include "operators/operators.H"
#include "parallel/particleDistribution.H"
#include "pressure/gradient/pressureGradient/pressureGradient.H"
#include "pressure/source/ppeSource/ppeSource.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace mps::pressure
{

projection::projection(const dictionary& schemes, const kernel::discretisation& disc, const laplacianModel& laplacian,
                       const freeSurface::freeSurfaceCriterion& criterion, std::unique_ptr<linearSolver> solver,
                       scalar rho)
    : disc_(disc), laplacian_(laplacian), criterion_(criterion), solver_(std::move(solver)), rho_(rho)
{
    const dictionary dict = schemes.subDictOrEmpty("pressurePoisson");
    source_ = ppeSource::New(dict, disc);
    const std::string configuration = dict.getOrDefault<std::string>("configuration", "predicted");
    if (configuration != "predicted" && configuration != "startOfStep")
        dict.fail("configuration",
                  "keyword 'configuration': expected predicted or startOfStep, not '" + configuration + "'");
    onPredictedPositions_ = configuration == "predicted";
    if (!onPredictedPositions_ && !source_->usesVelocity())
        dict.fail("configuration",
                  "keyword 'configuration': startOfStep needs a source that sees the velocity (source: mixed "
                  "or higherOrder); the number density at the start of the step holds nothing of u*");
    compressibility_ = dict.getOrDefault<double>("compressibility", 0.45e-9);
    clipNegativePressure_ = dict.getOrDefault<bool>("clipNegativePressure", true);
    reportDefect_ = dict.found("defectCorrections");
    defectCorrections_ = dict.getOrDefault<int>("defectCorrections", 0);
    if (defectCorrections_ < 0) dict.fail("defectCorrections", "keyword 'defectCorrections': expected a count >= 0");
    if (reportDefect_ && !source_->usesVelocity())
        dict.fail("defectCorrections",
                  "keyword 'defectCorrections': needs a source that sees the velocity (source: mixed or higherOrder)");
    if (!(compressibility_ >= 0.0 && std::isfinite(compressibility_)))
        dict.fail("compressibility", "keyword 'compressibility': expected a value >= 0 [1/Pa]");
    dict.checkUnknownKeys();
    if (!laplacian_.symmetric() && solver_ && solver_->needsSymmetricMatrix())
        schemes.subDictOrEmpty("laplacian")
            .fail("type", "keyword 'type': the " + laplacian_.description()
                              + " Laplacian makes the PPE matrix nonsymmetric, which " + solver_->description()
                              + " (system/mpsSolution) cannot solve: set solvers.p.solver to GMRES or BiCGStab");
    gradient_ = pressureGradient::New(schemes, disc);
}

projection::~projection() = default;

void projection::apply(particles& p, const neighbourList& nearList, const neighbourList& list, scalar dt, scalar time,
                       phaseTimers& timers)
{
    {
        phaseTimers::scope timer(timers, phaseTimers::operators);
        operators::numberDensity(p, nearList, disc_.reNumberDensity, p.numberDensity);
    }
    if (distribution())
    {
        phaseTimers::scope timer(timers, phaseTimers::halo);
        updateHalo(p.numberDensity);
    }
    {
        phaseTimers::scope timer(timers, phaseTimers::freeSurface);
        criterion_.markFreeSurface(p, disc_.numberDensity.n0, list);
    }
    if (distribution())
    {
        // A copy's flag is its owner's (the empty-cell test sees the owner's whole neighbourhood)
        phaseTimers::scope timer(timers, phaseTimers::halo);
        updateHalo(p.freeSurface);
    }
    {
        phaseTimers::scope timer(timers, phaseTimers::assembly);
        source_->prepare(p, nearList);
    }
    poissonSystem system = solve(p, list, dt, time, timers);
    if (reportDefect_) correctDefect(std::move(system), p, nearList, dt, time, timers);
    if (clipNegativePressure_)
        for (scalar& value : p.pressure) value = std::max(value, 0.0);
    phaseTimers::scope timer(timers, phaseTimers::correction);
    correct(p, nearList, dt);
}

poissonSystem projection::solve(particles& p, const neighbourList& list, scalar dt, scalar time, phaseTimers& timers)
{
    poissonSystem system;
    {
        phaseTimers::scope timer(timers, phaseTimers::assembly);
        system = assemble(p, list, laplacian_, *source_, compressibility_, rho_, dt, solver_->newEntryStorage(),
                          distribution());
    }

    // Warm start from the previous pressure.
    std::vector<scalar> x(system.size());
    for (std::size_t r = 0; r < system.size(); ++r) x[r] = system.dirichlet[r] ? 0.0 : p.pressure[system.particleOf[r]];
    solveSystem(system, x, "p", time, timers);

    std::fill(p.pressure.begin(), p.pressure.end(), 0.0);
    for (std::size_t r = 0; r < system.ownedRows; ++r)
    {
        // Dirichlet rows are p = 0 exactly, not to the solver's tolerance.
        const scalar value = system.dirichlet[r] ? 0.0 : x[r];
        p.pressure[system.particleOf[r]] = value;
    }
    if (distribution())
    {
        phaseTimers::scope timer(timers, phaseTimers::halo);
        updateHalo(p.pressure);
    }

    if (system.referencedClusters > 0)
    {
        std::cout << "    " << system.referencedClusters
                  << " cluster(s) without a free-surface particle: pressure referenced to p = 0 at one particle\n";
        if (!source_->keepsEnclosedWaterAtRest() && !warnedEnclosedWater_)
        {
            // Measured: a tank sealed on every side gains kinetic energy without bound under the
            // number-density source, and stays at rest under the mixed one (doc/stability.md).
            std::cout << "--> warning: water enclosed with no free surface is unstable under the number-density\n"
                         "    source of the PPE (its kinetic energy grows); set pressurePoisson.source: mixed in\n"
                         "    system/mpsSchemes (doc/stability.md). Said once.\n";
            warnedEnclosedWater_ = true;
        }
    }
    return system;
}

std::string projection::notDistributable() const
{
    if (!gradient_->distributed()) return "the pressure gradient of `gradient.type`";
    if (!source_->distributed()) return "the PPE source of `pressurePoisson.source`";
    return {};
}

void projection::solveSystem(const poissonSystem& system, std::vector<scalar>& x, const std::string& what, scalar time,
                             phaseTimers& timers)
{
    try
    {
        lastSolve_ = solver_->solve(system, x);
    }
    catch (const std::runtime_error& e)
    {
        // Over several ranks only a breakdown is met by every rank together; anything else may be
        // one rank's, which must stop them all (the solver's main), not wait for them here.
        if (system.distributed && !dynamic_cast<const solveBreakdown*>(&e)) throw;
        std::ostringstream os;
        os << "the pressure solve (" << what << ") failed at time " << time << " (" << system.unknowns()
           << " unknowns): " << e.what();
        throw blowUp(os.str());
    }
    const solveResult& result = lastSolve_;
    timers.add(phaseTimers::preconditioner, result.setupSeconds);
    timers.add(phaseTimers::solve, result.solveSeconds);
    statistics_.iterations += result.iterations;
    statistics_.maxIterations = std::max(statistics_.maxIterations, result.iterations);
    std::cout << "Belos " << solver_->description() << ":  Solving for " << what
              << ", Initial residual = " << result.initialResidual << ", Final residual = " << result.finalResidual
              << ", No Iterations " << result.iterations;
    if (result.preconditionerAge > 0) std::cout << " (preconditioner of " << result.preconditionerAge << " steps ago)";
    if (result.preconditionerRebuilt) std::cout << " (kept preconditioner failed; built a new one)";
    std::cout << "\n";
    if (!result.converged)
    {
        ++statistics_.notConverged;
        std::cout << "--> PPE not converged at time " << time << ": final residual " << result.finalResidual
                  << " > tolerance " << solver_->tolerance() << " after " << result.iterations
                  << " iterations (raise maxIter or change the preconditioner in system/mpsSolution)\n";
    }
}

void projection::velocityChange(const particles& p, const neighbourList& nearList, scalar dt,
                                std::vector<vector>& du) const
{
    gradient_->apply(p, nearList, p.pressure, du);
    const scalar factor = -dt / rho_;
    forEachParticle(p.size(), [&](std::size_t i)
                    { du[i] = p.type[i] == particleType::fluid ? vector(factor * du[i]) : vector::Zero(); });
}

void projection::correctDefect(poissonSystem system, particles& p, const neighbourList& nearList, scalar dt,
                               scalar time, phaseTimers& timers)
{
    // The matrix is the Laplacian model, not the divergence of the gradient model, so u* - (dt/rho)
    // <grad p> keeps a divergence the source did not ask for, and the next step's source projects
    // it again. Defect correction towards -D G p + c p = b (D the source's divergence, G the
    // gradient model, c the compressibility term), with the Laplacian's matrix as its
    // preconditioner: r = b - (-D G p + c p), and D G p = (rho/dt) (D u* - D u), u the velocity p
    // would give; p += A^-1 r. Only fluid rows: a wall particle's velocity is prescribed.
    const std::vector<scalar> b = system.rhs;
    const scalar c = compressibility_ * rho_ / (dt * dt);
    std::vector<scalar> divergenceStart, divergence;
    std::vector<vector> du, u;
    source_->velocityDivergence(p, nearList, p.velocity, divergenceStart);
    // The rows whose defect is corrected and measured: fluid unknowns
    auto corrected = [&](std::size_t r)
    { return !system.dirichlet[r] && p.type[system.particleOf[r]] == particleType::fluid; };
    // Over several ranks: this rank's rows, and the sums over all ranks
    const std::size_t ownRows = system.ownedRows;
    const parallel::communicator comm = ranks();
    // RMS of f(r, i) over those rows
    auto rms = [&](auto f)
    {
        std::vector<double> sums{0.0, 0.0}; // sum of squares, rows
        for (std::size_t r = 0; r < ownRows; ++r)
        {
            if (!corrected(r)) continue;
            const double value = f(r, static_cast<std::size_t>(system.particleOf[r]));
            sums[0] += value * value;
            sums[1] += 1.0;
        }
        comm.sum(sums);
        return sums[1] > 0.0 ? std::sqrt(sums[0] / sums[1]) : 0.0;
    };
    defectReport report;
    report.start = rms([&](std::size_t, std::size_t i) { return divergenceStart[i]; });
    for (int k = 0; k <= defectCorrections_; ++k)
    {
        {
            phaseTimers::scope timer(timers, phaseTimers::correction);
            velocityChange(p, nearList, dt, du);
            u = p.velocity;
            for (std::size_t i = 0; i < p.size(); ++i) u[i] += du[i];
            // The divergence reads u at the neighbours: a halo copy's is its owner's
            updateHalo(u);
            source_->velocityDivergence(p, nearList, u, divergence);
        }
        for (std::size_t r = 0; r < ownRows; ++r)
        {
            const std::size_t i = system.particleOf[r];
            system.rhs[r] =
                corrected(r) ? b[r] + rho_ / dt * (divergenceStart[i] - divergence[i]) - c * p.pressure[i] : 0.0;
        }
        // the defect as a divergence [1/s]
        report.left.push_back(rms([&](std::size_t r, std::size_t) { return dt / rho_ * system.rhs[r]; }));
        if (k == defectCorrections_) break;
        // The correction solves count in the run's PPE iterations, and age a kept preconditioner.
        std::vector<scalar> x(system.size(), 0.0);
        solveSystem(system, x, "p (defect correction " + std::to_string(k + 1) + ")", time, timers);
        for (std::size_t r = 0; r < ownRows; ++r)
            if (!system.dirichlet[r]) p.pressure[system.particleOf[r]] += x[r];
        updateHalo(p.pressure);
    }
    // Before the clipping of negative pressures, which the step applies after this.
    std::cout << "    defect correction, RMS over the fluid unknowns [1/s]: <div u*> " << report.start << "; left:";
    for (const double norm : report.left) std::cout << ' ' << norm;
    std::cout << "\n";
    lastDefect_ = std::move(report);
}

void projection::correct(particles& p, const neighbourList& nearList, scalar dt) const
{
    // u' = -(dt/rho) <grad p>,  u = u* + u';  r = r* + dt u' = r^n + dt u, or r = r^n + dt u
    std::vector<vector> du;
    velocityChange(p, nearList, dt, du);
    const bool onPredicted = onPredictedPositions_;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid) return;
                        p.velocity[i] += du[i];
                        p.position[i] += dt * (onPredicted ? du[i] : p.velocity[i]);
                    });
}

} // namespace mps::pressure
