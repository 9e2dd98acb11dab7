/*---------------------------------------------------------------------------*\
Class
    mps::pressure::projection

Description
    The pressure step of MPS (Koshizuka & Oka 1996), in one object: from the
    predicted velocities u*, on the positions of its configuration

        1. the number density n* and the free-surface particles (the
           criterion's delta0: the Dirichlet set, p = 0);
        2. the pressure Poisson equation, its matrix from the Laplacian model
           and its source from the source model (poissonSystem);
        3. the solve (a linearSolver: Belos and Ifpack2/MueLu), warm-started
           from the last pressure, negative pressures clipped when asked;
        4. the correction u = u* + u', u' = -(dt/rho) <grad p> with the
           pressure-gradient model, and the positions.

    The matrix is the Laplacian model's, not the divergence of the gradient
    model, so the corrected velocities keep a divergence the source did not
    ask for. defectCorrections N iterates towards the system whose matrix is
    that divergence of the gradient (the source's divergence D, the gradient
    model G), with the Laplacian's matrix as the preconditioner; it reports
    the divergence each iterate leaves (N = 0: the report alone).

    The configuration says where the step is taken:
      - predicted (Koshizuka & Oka): on r* = r + dt u*, which the predictor
        has moved the particles to; then r = r* + dt u'. A gravity wave
        feels its restoring pressure at the predicted surface, which damps
        it (doc/waves.md).
      - startOfStep (the projection of Cummins & Rudman 1999, symplectic
        Euler in time): on the positions r^n at the start of the step, which
        the predictor leaves where they are; then r = r^n + dt u. Needs a
        source that sees u* (mixed, higherOrder): n at r^n holds nothing of
        it.

    Usage (system/mpsSchemes)
        pressurePoisson:
          configuration: predicted     # predicted | startOfStep
          source: numberDensity        # the source model (ppeSource) and its entries
          compressibility: 0.45e-9     # alpha [1/Pa]: alpha rho/dt^2 p added to -lap p
          clipNegativePressure: true   # negative pressures set to 0 after the solve
          defectCorrections: 0         # given: the divergence the step leaves is reported; N > 0:
                                       # N more solves towards -D G p + c p = b (doc/waves.md)
        gradient:
          type: minimumPressure        # the pressure-gradient model
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "kernel/discretisation.H"
#include "parallel/haloExchanges.H"
#include "pressure/linearSolver.H"
#include "pressure/poissonSystem.H"

#include <memory>
#include <string>
#include <vector>

namespace mps
{
class dictionary;
class laplacianModel;
class neighbourList;
class phaseTimers;
class ppeSource;
class pressureGradient;
namespace freeSurface
{
class freeSurfaceCriterion;
}
} // namespace mps

namespace mps::pressure
{

class projection : public parallel::haloExchanges
{
public:
    //- The solves of the run so far
    struct statistics
    {
        long iterations = 0;
        int maxIterations = 0;
        long notConverged = 0;
    };

    //- Reads `pressurePoisson` and `gradient` of system/mpsSchemes; the Laplacian and the
    //  criterion are the solver's (shared with the viscosity and the surface layer)
    projection(const dictionary& schemes, const kernel::discretisation& disc, const laplacianModel& laplacian,
               const freeSurface::freeSurfaceCriterion& criterion, std::unique_ptr<linearSolver> solver, scalar rho);
    ~projection();

    //- The pressure step at r* (or r^n), u* over dt to `time`: p.numberDensity, p.freeSurface and
    //  p.pressure of the step, velocities and positions of fluid particles corrected. nearList
    //  reaches the number-density and gradient radii, list the Laplacian's. Throws blowUp when
    //  the solve breaks down.
    void apply(particles& p, const neighbourList& nearList, const neighbourList& list, scalar dt, scalar time,
               phaseTimers& timers);

    //- Is the step taken on the predicted positions r* (else on the start-of-step ones)?
    bool onPredictedPositions() const { return onPredictedPositions_; }

    const statistics& solves() const { return statistics_; }
    //- With defectCorrections given, of the last step, RMS over the fluid unknowns [1/s]: <div u*>,
    //  and the divergence defect after the first solve and after each correction (before the
    //  clipping of negative pressures)
    struct defectReport
    {
        double start = 0.0;
        std::vector<double> left;
    };
    const defectReport& lastDefect() const { return lastDefect_; }
    const linearSolver& solver() const { return *solver_; }
    //- The next step as a run restarted here takes it (linearSolver::startAfresh)
    void startAfresh() { solver_->startAfresh(); }

    // Over the ranks of a distribution (setDistribution; none: serial) the PPE is solved over all
    // of them, and the halo copies get their owners' number density, flags and pressure.
    //- Does the case use what the step over several ranks does not have yet? (its name, or empty)
    std::string notDistributable() const;

private:
    //- Assembles and solves the PPE into p.pressure (not clipped); returns the system
    poissonSystem solve(particles& p, const neighbourList& list, scalar dt, scalar time, phaseTimers& timers);
    //- One solve of system from x, into x and lastSolve_: its log line ("Solving for WHAT"),
    //  timers and statistics; throws blowUp when it breaks down
    void solveSystem(const poissonSystem& system, std::vector<scalar>& x, const std::string& what, scalar time,
                     phaseTimers& timers);
    //- du = -(dt/rho) <grad p> of the fluid particles, 0 of the others
    void velocityChange(const particles& p, const neighbourList& nearList, scalar dt, std::vector<vector>& du) const;
    //- defectCorrections_ solves more towards the divergence of the gradient model as the matrix
    void correctDefect(poissonSystem system, particles& p, const neighbourList& nearList, scalar dt, scalar time,
                       phaseTimers& timers);
    void correct(particles& p, const neighbourList& nearList, scalar dt) const;

    kernel::discretisation disc_;
    const laplacianModel& laplacian_;
    const freeSurface::freeSurfaceCriterion& criterion_;
    std::unique_ptr<ppeSource> source_;
    std::unique_ptr<pressureGradient> gradient_;
    std::unique_ptr<linearSolver> solver_;
    scalar rho_;
    //- alpha [1/Pa]
    scalar compressibility_;
    bool clipNegativePressure_;
    //- Solves after the first towards -D G p + c p = b (0: the Laplacian model's system alone)
    int defectCorrections_ = 0;
    //- defectCorrections given (0 too): the divergence each correction leaves is reported
    bool reportDefect_ = false;
    defectReport lastDefect_;
    //- The last solve's result
    solveResult lastSolve_;
    bool onPredictedPositions_;
    statistics statistics_;
    bool warnedEnclosedWater_ = false;
};

} // namespace mps::pressure
