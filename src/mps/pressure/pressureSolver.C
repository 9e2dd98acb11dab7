// The one translation unit that includes Trilinos (compiling it takes ~20 s).
#include "pressure/pressureSolver.H"

#include "io/dictionary.H"

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mps::pressure
{

using matrixType = Tpetra::CrsMatrix<scalar>;
using operatorType = Tpetra::Operator<scalar>;
using multiVectorType = Tpetra::MultiVector<scalar>;
using mapType = Tpetra::Map<>;
using rowMatrixType = Tpetra::RowMatrix<scalar>;
using localOrdinal = mapType::local_ordinal_type;
using globalOrdinal = mapType::global_ordinal_type;

struct parallelSession::impl
{
    Tpetra::ScopeGuard guard;
    impl(int& argc, char**& argv) : guard(&argc, &argv) {}
};

parallelSession::parallelSession(int& argc, char**& argv) : impl_(std::make_unique<impl>(argc, argv)) {}
parallelSession::~parallelSession() = default;

namespace
{

//- A YAML map of Trilinos parameters to a ParameterList; scalars become int, double, bool or string.
void toParameterList(const YAML::Node& node, Teuchos::ParameterList& list)
{
    for (auto it = node.begin(); it != node.end(); ++it)
    {
        const std::string key = it->first.Scalar();
        const YAML::Node& value = it->second;
        if (value.IsMap())
        {
            toParameterList(value, list.sublist(key));
            continue;
        }
        const std::string text = value.Scalar();
        int i = 0;
        double d = 0.0;
        bool b = false;
        if (YAML::convert<int>::decode(value, i) && text.find_first_of(".eE") == std::string::npos)
            list.set(key, i);
        else if (YAML::convert<double>::decode(value, d))
            list.set(key, d);
        else if (text == "true" || text == "false")
            list.set(key, text == "true");
        else if (YAML::convert<bool>::decode(value, b) && (text == "True" || text == "False"))
            list.set(key, b);
        else
            list.set(key, text);
    }
}

using rowMapView = matrixType::local_graph_device_type::row_map_type::non_const_type;
using entriesView = matrixType::local_graph_device_type::entries_type::non_const_type;
using valuesView = matrixType::local_matrix_device_type::values_type;

//- Entry arrays kept across steps. The matrix changes size a little every step; arrays allocated
//  anew each time scatter the heap, and the resident memory grows with the length of the run. A
//  buffer is free when no matrix holds a view of it any more (the pool's own views are its only
//  references); at most two are in use at once: the kept preconditioner's matrix and the next one.
struct entryPool
{
    struct buffer
    {
        entriesView columns;
        valuesView values;
        bool isFree() const { return columns.use_count() == 1 && values.use_count() == 1; }
    };
    std::vector<buffer> buffers;

    buffer& take(std::size_t entries)
    {
        buffer* spare = nullptr;
        for (auto& b : buffers)
        {
            if (!b.isFree()) continue;
            if (b.values.extent(0) >= entries) return b;
            spare = &b;
        }
        if (!spare) spare = &buffers.emplace_back();
        // Room for the next steps' growth; the old arrays go first (less peak memory).
        const std::size_t capacity = entries + entries / 16 + 64;
        *spare = buffer{};
        spare->columns = entriesView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "columnIndices"), capacity);
        spare->values = valuesView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "values"), capacity);
        return *spare;
    }
};

//- Entry storage in the views the matrix will be built on (they are reference counted: the
//  matrix keeps them alive after this goes): the leading part of a pooled buffer
struct kokkosEntries : entryStorage
{
    entriesView columnView;
    valuesView valueView;
    std::shared_ptr<entryPool> pool;

    explicit kokkosEntries(std::shared_ptr<entryPool> from) : pool(std::move(from)) {}

    void allocate(std::size_t entries) override
    {
        const entryPool::buffer& b = pool->take(entries);
        const auto leading = std::make_pair(std::size_t{0}, entries);
        columnView = Kokkos::subview(b.columns, leading);
        valueView = Kokkos::subview(b.values, leading);
    }
    std::int32_t* columns() override { return columnView.data(); }
    scalar* values() override { return valueView.data(); }
};

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

struct pressureSolver::impl
{
    std::string solverName;
    std::string preconditionerType;
    scalar tolerance = 1e-8;
    int maxIter = 1000;
    Teuchos::RCP<Teuchos::ParameterList> preconditionerParameters = Teuchos::rcp(new Teuchos::ParameterList);
    //- All ranks, for a system distributed over them; this rank alone for a serial one (a case run
    //  without -parallel solves its own system, whatever mpirun started)
    Teuchos::RCP<const Teuchos::Comm<int>> world = Tpetra::getDefaultComm();
    Teuchos::RCP<const Teuchos::Comm<int>> self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    Belos::SolverFactory<scalar, multiVectorType, operatorType> factory;
    std::shared_ptr<entryPool> entries = std::make_shared<entryPool>();

    // Reuse of the preconditioner across solves whose rows are the same particles. M was built
    // from an earlier matrix; it is still a fixed operator (symmetric positive definite for a
    // symmetric Laplacian), so the Krylov method converges with it, only in more iterations as
    // the matrix drifts away.
    int reuseMaxSteps = 0;
    double reuseIterationGrowth = 1.5;
    Teuchos::RCP<const mapType> map;
    std::vector<std::int64_t> rowIds;
    Teuchos::RCP<operatorType> M;
    int preconditionerAge = 0;
    int iterationsWhenBuilt = 0;
    bool rebuildNext = true;

    Teuchos::RCP<operatorType> buildPreconditioner(const Teuchos::RCP<matrixType>& A) const;
    //- Replace M by one built from A (the old one goes first: less peak memory)
    void newPreconditioner(const Teuchos::RCP<matrixType>& A)
    {
        M = Teuchos::null;
        // The eigenvalue estimates (MueLu's prolongator smoothing, Ifpack2's Chebyshev) start from
        // random vectors drawn with std::rand(): the same seed each time makes the preconditioner
        // a function of A alone, the same in a restarted run as in the run that went on.
        std::srand(1);
        M = buildPreconditioner(A);
        preconditionerAge = 0;
    }
    //- The error of a Krylov breakdown that a new preconditioner did not cure
    solveBreakdown breakdown(const std::string& when, const std::string& failure) const
    {
        return solveBreakdown(solverName + " + " + preconditionerType + " broke down " + when + ": " + failure
                              + " (a preconditioner that is not positive definite; choose another one in "
                                "system/mpsSolution)");
    }
    //- Belos solve of A x = b, preconditioned by M if there is one; returns converged, sets
    //  iterations. A breakdown (CG meeting a preconditioner that is not positive definite) is not
    //  converged, with its message in `failure`.
    bool krylov(const Teuchos::RCP<matrixType>& A, multiVectorType& x, const multiVectorType& b, int& iterations,
                std::string& failure);
};

Teuchos::RCP<operatorType> pressureSolver::impl::buildPreconditioner(const Teuchos::RCP<matrixType>& A) const
{
    if (preconditionerType == "none") return Teuchos::null;
    if (preconditionerType == "MueLu")
    {
        Teuchos::ParameterList muelu(*preconditionerParameters);
        if (!muelu.isParameter("verbosity")) muelu.set("verbosity", std::string("none"));
        if (A->getComm()->getSize() > 1 && !muelu.isParameter("coarse: type"))
        {
            // The default coarse solve (a direct one through Amesos2) left CG unconverged on 2 ranks (the
            // distributed test system: no convergence in 2000 iterations); symmetric Gauss-Seidel
            // sweeps on the coarse level keep the V-cycle symmetric, as CG needs.
            muelu.set("coarse: type", std::string("RELAXATION"));
            muelu.sublist("coarse: params").set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
            muelu.sublist("coarse: params").set("relaxation: sweeps", 4);
        }
        return MueLu::CreateTpetraPreconditioner(Teuchos::rcp_static_cast<operatorType>(A), muelu);
    }
    auto prec = Ifpack2::Factory::create<rowMatrixType>(preconditionerType, A);
    prec->setParameters(*preconditionerParameters);
    prec->initialize();
    prec->compute();
    return prec;
}

bool pressureSolver::impl::krylov(const Teuchos::RCP<matrixType>& A, multiVectorType& x, const multiVectorType& b,
                                  int& iterations, std::string& failure)
{
    auto problem = Teuchos::rcp(new Belos::LinearProblem<scalar, multiVectorType, operatorType>(
        A, Teuchos::rcpFromRef(x), Teuchos::rcpFromRef(b)));
    if (!M.is_null())
    {
        // Right preconditioning: Belos' BiCGStab has no left form, and the residual the solver
        // monitors is then the true one for every method.
        problem->setRightPrec(M);
    }
    problem->setProblem();

    auto params = Teuchos::rcp(new Teuchos::ParameterList);
    params->set("Convergence Tolerance", tolerance);
    params->set("Maximum Iterations", maxIter);
    params->set("Implicit Residual Scaling", std::string("Norm of RHS"));
    params->set("Explicit Residual Scaling", std::string("Norm of RHS"));
    static const std::map<std::string, std::string> belosName{
        {"CG", "PSEUDOBLOCK CG"}, {"GMRES", "PSEUDOBLOCK GMRES"}, {"BiCGStab", "BICGSTAB"}};
    if (solverName == "GMRES")
    {
        params->set("Num Blocks", std::min(maxIter, 100));
    }
    auto solver = factory.create(belosName.at(solverName), params);
    solver->setProblem(problem);
    try
    {
        const Belos::ReturnType status = solver->solve();
        iterations = solver->getNumIters();
        return status == Belos::Converged;
    }
    catch (const std::exception& e)
    {
        iterations = solver->getNumIters();
        const std::string what = e.what();
        // Belos prefixes its source location and throw count; keep the sentence.
        const auto sentence = what.find("Belos::");
        failure = sentence == std::string::npos ? what : what.substr(sentence);
        while (!failure.empty() && std::isspace(static_cast<unsigned char>(failure.back()))) failure.pop_back();
        return false;
    }
}

pressureSolver::pressureSolver(const dictionary& solution) : impl_(std::make_unique<impl>())
{
    const dictionary solvers = solution.subDict("solvers");
    const dictionary p = solvers.subDict("p");
    impl_->solverName = p.getChoice("solver", {"CG", "GMRES", "BiCGStab"}, "CG");
    impl_->tolerance = p.getOrDefault<double>("tolerance", 1e-8);
    impl_->maxIter = p.getOrDefault<int>("maxIter", 1000);
    if (!(impl_->tolerance > 0.0 && impl_->tolerance < 1.0))
    {
        p.fail("tolerance", "keyword 'tolerance': expected a relative tolerance in (0, 1)");
    }
    if (impl_->maxIter < 1)
    {
        p.fail("maxIter", "keyword 'maxIter': expected a positive integer");
    }
    const dictionary pc = p.subDictOrEmpty("preconditioner");
    impl_->preconditionerType =
        pc.getChoice("type", {"none", "RELAXATION", "CHEBYSHEV", "RILUK", "ILUT", "MueLu"}, "MueLu");
    if (pc.found("parameters"))
    {
        const dictionary params = pc.subDict("parameters");
        toParameterList(params.node(), *impl_->preconditionerParameters);
    }
    else if (impl_->preconditionerType == "RELAXATION")
    {
        impl_->preconditionerParameters->set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
    }
    else if (impl_->preconditionerType == "MueLu")
    {
        // Measured on the dam break (doc/benchmarks.md). The smoother is a forward Gauss-Seidel sweep
        // before the coarse correction and a backward one after it (a symmetric V-cycle, as CG
        // needs), not Chebyshev: with Chebyshev's estimated eigenvalue bound the V-cycle was at
        // times not positive definite and CG broke down (hydrostatic tank, t = 0.75 s).
        auto& parameters = *impl_->preconditionerParameters;
        parameters.set("multigrid algorithm", std::string("sa"));
        parameters.set("smoother: pre type", std::string("RELAXATION"));
        parameters.sublist("smoother: pre params").set("relaxation: type", std::string("Gauss-Seidel"));
        parameters.set("smoother: post type", std::string("RELAXATION"));
        parameters.sublist("smoother: post params").set("relaxation: type", std::string("Gauss-Seidel"));
        parameters.sublist("smoother: post params").set("relaxation: backward mode", true);
        parameters.set("coarse: max size", 500);
        // The 3.1 l0 Laplacian couples each particle to about 26 others; aggregating over all of
        // them coarsens 33 to 1 and CG took 14.5 iterations. Leaving the weak couplings (below 4 %
        // of the diagonal: beyond about 1.8 l0) out of the aggregation graph gives aggregates of
        // the nearest 3 x 3 particles, 9 to 1, and 7 iterations (doc/benchmarks.md).
        parameters.set("aggregation: drop tol", 0.04);
    }
    const dictionary reuse = pc.subDictOrEmpty("reuse");
    impl_->reuseMaxSteps = reuse.getOrDefault<int>("maxSteps", 0);
    impl_->reuseIterationGrowth = reuse.getOrDefault<double>("iterationGrowth", 1.5);
    if (impl_->reuseMaxSteps < 0)
    {
        reuse.fail("maxSteps", "keyword 'maxSteps': expected the number of solves a preconditioner is kept "
                               "(an integer >= 0; 0 builds one every solve)");
    }
    if (!(impl_->reuseIterationGrowth >= 1.0))
    {
        reuse.fail("iterationGrowth", "keyword 'iterationGrowth': expected a ratio >= 1 of the iterations with "
                                      "a kept preconditioner to those with a new one");
    }
    reuse.checkUnknownKeys();
    pc.checkUnknownKeys();
    p.checkUnknownKeys();
    solvers.checkUnknownKeys();
}

pressureSolver::~pressureSolver() = default;

std::shared_ptr<entryStorage> pressureSolver::newEntryStorage() const
{
    return std::make_shared<kokkosEntries>(impl_->entries);
}

std::string pressureSolver::description() const { return impl_->solverName + " + " + impl_->preconditionerType; }

scalar pressureSolver::tolerance() const { return impl_->tolerance; }

void pressureSolver::startAfresh()
{
    impl_->M = Teuchos::null;
    impl_->rebuildNext = true;
}

bool pressureSolver::needsSymmetricMatrix() const { return impl_->solverName == "CG"; }

solveResult pressureSolver::solve(const poissonSystem& system, std::vector<scalar>& x)
{
    solveResult result;
    const auto setupStart = std::chrono::steady_clock::now();
    impl& d = *impl_;
    // A system over several ranks numbers its rows globally; every rank then takes part in every
    // call below, with or without rows of its own.
    const bool distributed = system.distributed;
    static_assert(sizeof(globalOrdinal) == sizeof(std::int64_t));
    const auto& comm = distributed ? d.world : d.self;
    const std::size_t m = system.ownedRows;
    auto everywhere = [&](bool mine)
    {
        int local = mine ? 1 : 0, all = local;
        if (distributed) Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, local, Teuchos::outArg(all));
        return all != 0;
    };
    if (everywhere(m == 0))
    {
        return result;
    }
    // The rows of this rank (a kept preconditioner acts on them; the halo copies' columns may change)
    const std::vector<std::int64_t> rowIds(system.rowIds.begin(), system.rowIds.begin() + std::ptrdiff_t(m));
    const bool sameRows = everywhere(!d.map.is_null() && d.rowIds == rowIds && d.map->getComm() == comm);
    if (!sameRows)
    {
        if (distributed)
        {
            const Teuchos::ArrayView<const globalOrdinal> owned(
                reinterpret_cast<const globalOrdinal*>(system.globalRow.data()), static_cast<Teuchos::Ordinal>(m));
            d.map = Teuchos::rcp(new mapType(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), owned, 0, comm));
        }
        else
        {
            d.map = Teuchos::rcp(new mapType(static_cast<Tpetra::global_size_t>(m), 0, comm));
        }
        d.rowIds = rowIds;
        d.M = Teuchos::null;
        d.rebuildNext = true;
    }
    const auto& map = d.map;
    const bool keep = d.reuseMaxSteps > 0 && !d.rebuildNext && !d.M.is_null() && d.preconditionerAge < d.reuseMaxSteps;
    if (!keep)
    {
        d.M = Teuchos::null; // the old one (and the matrix it holds) goes before the new matrix is built
    }

    // The compressed rows go into the Kokkos views Tpetra keeps: the entries were assembled into
    // them (newEntryStorage), or are copied once (a system assembled into plain vectors).
    const std::size_t nnz = system.columns.size();
    rowMapView rowPointers(Kokkos::view_alloc(Kokkos::WithoutInitializing, "rowPointers"), m + 1);
    for (std::size_t r = 0; r <= m; ++r) rowPointers(r) = static_cast<size_t>(system.rowOffsets[r]);
    kokkosEntries entries(d.entries);
    if (const auto* own = dynamic_cast<const kokkosEntries*>(system.storage.get());
        own && own->columnView.data() == system.columns.data() && own->valueView.data() == system.values.data())
    {
        entries = *own; // the views themselves (reference counted), not their contents
    }
    else
    {
        entries.allocate(nnz);
        std::copy(system.columns.data(), system.columns.data() + nnz, entries.columns());
        std::copy(system.values.data(), system.values.data() + nnz, entries.values());
    }
    // The columns: this rank's rows, then its halo copies' (numbered by their owners)
    Teuchos::RCP<const mapType> columnMap = map;
    if (distributed)
    {
        const Teuchos::ArrayView<const globalOrdinal> all(
            reinterpret_cast<const globalOrdinal*>(system.globalRow.data()),
            static_cast<Teuchos::Ordinal>(system.size()));
        columnMap = Teuchos::rcp(new mapType(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), all, 0, comm));
    }
    auto A = Teuchos::rcp(new matrixType(map, columnMap, rowPointers, entries.columnView, entries.valueView));
    A->fillComplete(map, map);

    multiVectorType b(map, 1);
    multiVectorType solution(map, 1);
    {
        auto bView = b.getDataNonConst(0);
        auto xView = solution.getDataNonConst(0);
        for (std::size_t r = 0; r < m; ++r)
        {
            bView[r] = system.rhs[r];
            xView[r] = x[r];
        }
    }
    auto residualNorm = [&](const multiVectorType& v)
    {
        multiVectorType r(map, 1);
        A->apply(v, r);
        r.update(1.0, b, -1.0);
        Teuchos::Array<scalar> norm(1);
        r.norm2(norm());
        return norm[0];
    };
    Teuchos::Array<scalar> bNormArray(1);
    b.norm2(bNormArray());
    const scalar bNorm = bNormArray[0];
    if (bNorm == 0.0)
    {
        // A is non-singular (see poissonSystem), so b = 0 gives p = 0 exactly.
        std::fill(x.begin(), x.end(), 0.0);
        return result;
    }
    result.initialResidual = residualNorm(solution) / bNorm;
    if (result.initialResidual <= d.tolerance)
    {
        result.finalResidual = result.initialResidual;
        return result;
    }

    if (!keep)
    {
        d.newPreconditioner(A);
    }
    result.setupSeconds = secondsSince(setupStart);

    const auto solveStart = std::chrono::steady_clock::now();
    multiVectorType warmStart(solution, Teuchos::Copy);
    std::string failure;
    bool converged = d.krylov(A, solution, b, result.iterations, failure);
    int iterationsWithThisPreconditioner = result.iterations;
    if (!failure.empty() && !keep)
    {
        throw d.breakdown("with a new preconditioner", failure);
    }
    if (!converged && keep)
    {
        // A kept preconditioner that no longer does: start again with a new one.
        const auto rebuildStart = std::chrono::steady_clock::now();
        d.newPreconditioner(A);
        result.setupSeconds += secondsSince(rebuildStart);
        Tpetra::deep_copy(solution, warmStart);
        int more = 0;
        failure.clear();
        converged = d.krylov(A, solution, b, more, failure);
        if (!failure.empty())
        {
            throw d.breakdown("with a kept and with a new preconditioner", failure);
        }
        result.iterations += more;
        iterationsWithThisPreconditioner = more;
        result.preconditionerRebuilt = true;
    }
    result.preconditionerAge = d.preconditionerAge;
    if (d.preconditionerAge == 0)
    {
        d.iterationsWhenBuilt = iterationsWithThisPreconditioner;
    }
    d.rebuildNext = d.preconditionerAge > 0
                    && iterationsWithThisPreconditioner > d.reuseIterationGrowth * std::max(d.iterationsWhenBuilt, 1);
    ++d.preconditionerAge;
    result.finalResidual = residualNorm(solution) / bNorm;
    // The recursive residual can drift from the true one; judge by the true one, with slack for round-off.
    result.converged = converged || result.finalResidual <= 10.0 * d.tolerance;
    result.solveSeconds = secondsSince(solveStart);

    auto xView = solution.getData(0);
    for (std::size_t r = 0; r < m; ++r) x[r] = xView[r];
    return result;
}

} // namespace mps::pressure
