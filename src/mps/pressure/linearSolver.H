/*---------------------------------------------------------------------------*\
Class
    mps::pressure::linearSolver

Description
    What the pressure projection needs of a solver of its Poisson system:
    the interface that keeps the Trilinos solve (pressureSolver, the one
    translation unit with Trilinos headers) out of the rest of the library.
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/poissonSystem.H"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mps::pressure
{

//- A Krylov breakdown the solver could not cure. Its convergence is decided from values reduced
//  over all ranks, so over several ranks every rank meets it together.
class solveBreakdown : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

struct solveResult
{
    //- |b - A x0| / |b| for the warm start x0
    scalar initialResidual = 0.0;
    //- |b - A x| / |b| of the returned x (computed, not estimated)
    scalar finalResidual = 0.0;
    int iterations = 0;
    bool converged = true;
    //- Solves the preconditioner had served before this one (0: built for this solve)
    int preconditionerAge = 0;
    //- A kept preconditioner failed to converge and was built again for this solve
    bool preconditionerRebuilt = false;
    //- Wall time of matrix set-up + preconditioner construction, and of the Krylov solve [s]
    double setupSeconds = 0.0;
    double solveSeconds = 0.0;
};

class linearSolver
{
public:
    virtual ~linearSolver() = default;

    //- Storage for assemble() in the arrays the solver's matrix keeps: a system assembled into it
    //  is solved without a copy of its entries (null: plain vectors)
    virtual std::shared_ptr<entryStorage> newEntryStorage() const = 0;

    //- Solve; x holds the warm start on entry and the solution on return. Throws
    //  std::runtime_error on a breakdown
    virtual solveResult solve(const poissonSystem& system, std::vector<scalar>& x) = 0;

    //- One-line description for the log ("CG + RELAXATION")
    virtual std::string description() const = 0;

    //- The Krylov method asks for a symmetric positive definite matrix (CG)
    virtual bool needsSymmetricMatrix() const = 0;

    //- Relative residual the solve aims at [-]
    virtual scalar tolerance() const = 0;

    //- Forget what earlier solves left for the next (a kept preconditioner): the next solve is the
    //  one a run restarted here makes
    virtual void startAfresh() {}
};

} // namespace mps::pressure
