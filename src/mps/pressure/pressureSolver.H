/*---------------------------------------------------------------------------*\
Class
    mps::pressure::pressureSolver

Description
    Solves a poissonSystem with Trilinos: the matrix becomes a
    Tpetra::CrsMatrix built from the compressed rows, solved by a Belos Krylov
    method with an Ifpack2 or MueLu preconditioner, warm-started from the
    given vector. All Trilinos headers stay in pressureSolver.C.

    Usage (system/mpsSolution)
        solvers:
          p:
            solver: CG              # CG | GMRES | BiCGStab
            tolerance: 1e-8         # on |b - A x| / |b|
            maxIter: 1000
            preconditioner:
              type: MueLu           # none | RELAXATION | CHEBYSHEV | RILUK | ILUT | MueLu
              parameters:           # handed to Ifpack2 / MueLu as they are; without them MueLu gets
                "multigrid algorithm": sa   # these, RELAXATION symmetric Gauss-Seidel
                "smoother: pre type": RELAXATION
                "smoother: pre params": {"relaxation: type": Gauss-Seidel}
                "smoother: post type": RELAXATION
                "smoother: post params": {"relaxation: type": Gauss-Seidel, "relaxation: backward mode": true}
                "coarse: max size": 500
                "aggregation: drop tol": 0.04   # aggregates of the nearest 3 x 3 particles
              reuse:                # keep the preconditioner while the rows are the same particles
                maxSteps: 0         # solves one preconditioner serves (0: a new one every solve)
                iterationGrowth: 1.5  # build a new one after a solve that took this many times
                                    # the iterations of the solve it was built for

    A kept preconditioner was built from an earlier matrix: it is still a fixed
    operator (symmetric positive definite for a symmetric Laplacian), so the
    Krylov method converges with it; a solve that
    fails with it is repeated once with a new one. A Krylov breakdown with a
    new preconditioner throws std::runtime_error naming it. The rows stay the same while
    the particles keep their order (see poissonSystem).

    parallelSession owns MPI and Kokkos (a Tpetra::ScopeGuard) for the
    lifetime of a program that solves.
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/linearSolver.H"

#include <memory>
#include <string>

namespace mps
{
class dictionary;
}

namespace mps::pressure
{

class parallelSession
{
public:
    parallelSession(int& argc, char**& argv);
    ~parallelSession();
    parallelSession(const parallelSession&) = delete;
    parallelSession& operator=(const parallelSession&) = delete;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

class pressureSolver : public linearSolver
{
public:
    //- Read `solvers.p` of system/mpsSolution
    explicit pressureSolver(const dictionary& solution);
    ~pressureSolver() override;

    std::shared_ptr<entryStorage> newEntryStorage() const override;
    solveResult solve(const poissonSystem& system, std::vector<scalar>& x) override;
    std::string description() const override;
    scalar tolerance() const override;
    bool needsSymmetricMatrix() const override;
    void startAfresh() override;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

} // namespace mps::pressure
