// The Trilinos solve: every solver and preconditioner the case can choose solves an assembled PPE.
#include "core/phaseTimers.H"
#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"
#include "inputErrorOf.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/standard/standard.H"
#include "pressure/pressureSolver.H"
#include "pressure/projection/projection.H"
#include "pressure/source/numberDensity/numberDensity.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace mps;

namespace
{

//- A 30 x 20 block (or nx x ny) with a free-surface top row; `drift` shifts the source and moves some
//  particles, `extraSurface` more surface particles, as from one time step to the next.
pressure::poissonSystem hydrostaticLikeSystem(neighbourList& list, double drift = 0.0, int extraSurface = 0,
                                              std::shared_ptr<pressure::entryStorage> storage = nullptr, int nx = 30,
                                              int ny = 20)
{
    const double l0 = 0.01;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    particles p = test::squareLattice(nx, ny, l0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int row = static_cast<int>(i) / nx, column = static_cast<int>(i) % nx;
        p.freeSurface[i] = row == ny - 1 || (row == ny - 2 && column < extraSurface);
        p.numberDensity[i] = disc.numberDensity.n0 * (1.0 + 0.01 * std::sin(0.37 * static_cast<double>(i) + drift));
        p.position[i].y() += 0.05 * l0 * drift * std::sin(0.11 * static_cast<double>(i));
    }
    list.build(p.position, disc.largestRadius());
    const dictionary noEntries = dictionary::parse("", "system/mpsSchemes");
    return pressure::assemble(p, list, laplacianModels::standard(noEntries, disc),
                              ppeSources::numberDensity(noEntries, disc), 0.45e-9, 1000.0, 1e-3, std::move(storage));
}

double relativeResidual(const pressure::poissonSystem& s, const std::vector<double>& x)
{
    double r2 = 0.0, b2 = 0.0;
    for (std::size_t r = 0; r < s.size(); ++r)
    {
        double ax = 0.0;
        for (auto k = s.rowOffsets[r]; k < s.rowOffsets[r + 1]; ++k) ax += s.values[k] * x[s.columns[k]];
        r2 += (s.rhs[r] - ax) * (s.rhs[r] - ax);
        b2 += s.rhs[r] * s.rhs[r];
    }
    return std::sqrt(r2 / b2);
}

} // namespace

struct solverChoice
{
    std::string solver, preconditioner;
    // How CTest and GoogleTest print the parameter (instead of its bytes or pointers).
    friend void PrintTo(const solverChoice& c, std::ostream* os) { *os << c.solver << " + " << c.preconditioner; }
};

class pressureSolverChoices : public ::testing::TestWithParam<solverChoice>
{
};

TEST_P(pressureSolverChoices, solvesToTolerance)
{
    const auto& [solver, preconditioner] = GetParam();
    const std::string text =
        std::string("solvers:\n  p:\n    solver: ") + solver
        + "\n    tolerance: 1e-10\n    maxIter: 2000\n    preconditioner:\n      type: " + preconditioner + "\n";
    pressure::pressureSolver s(dictionary::parse(text, "mpsSolution"));
    neighbourList list;
    const auto system = hydrostaticLikeSystem(list);
    std::vector<double> x(system.size(), 0.0);
    const auto result = s.solve(system, x);
    EXPECT_TRUE(result.converged) << s.description();
    EXPECT_GT(result.iterations, 0);
    EXPECT_LT(result.finalResidual, 1e-9);
    EXPECT_NEAR(relativeResidual(system, x), result.finalResidual, 1e-12) << "the reported residual is the true one";

    // Warm start from the solution: no iteration needed.
    const auto again = s.solve(system, x);
    EXPECT_LE(again.iterations, 1);
}

INSTANTIATE_TEST_SUITE_P(solversAndPreconditioners, pressureSolverChoices,
                         ::testing::Values(solverChoice{"CG", "none"}, solverChoice{"CG", "RELAXATION"},
                                           solverChoice{"CG", "CHEBYSHEV"}, solverChoice{"CG", "MueLu"},
                                           solverChoice{"GMRES", "RILUK"}, solverChoice{"GMRES", "ILUT"},
                                           solverChoice{"BiCGStab", "RELAXATION"}),
                         [](const auto& info) { return info.param.solver + "_" + info.param.preconditioner; });

// The default MueLu hierarchy aggregates each particle with its nearest neighbours only (the weak
// couplings of the 3.1 l0 stencil left out of the aggregation graph): CG needs fewer iterations than
// with aggregates over the whole stencil, which coarsen about 33 to 1 (doc/benchmarks.md).
TEST(pressureSolver, defaultMueLuAggregatesTheNearestParticlesOnly)
{
    const std::string head = "solvers:\n  p:\n    solver: CG\n    tolerance: 1e-8\n    maxIter: 500\n"
                             "    preconditioner:\n      type: MueLu\n";
    const std::string wholeStencil = head
                                     + "      parameters:\n"
                                       "        \"multigrid algorithm\": sa\n"
                                       "        \"smoother: pre type\": RELAXATION\n"
                                       "        \"smoother: pre params\": {\"relaxation: type\": Gauss-Seidel}\n"
                                       "        \"smoother: post type\": RELAXATION\n"
                                       "        \"smoother: post params\": {\"relaxation: type\": Gauss-Seidel, "
                                       "\"relaxation: backward mode\": true}\n"
                                       "        \"coarse: max size\": 500\n";
    neighbourList list;
    const auto system = hydrostaticLikeSystem(list, 0.0, 0, nullptr, 200, 60);
    const auto iterationsWith = [&](const std::string& text)
    {
        pressure::pressureSolver s(dictionary::parse(text, "mpsSolution"));
        std::vector<double> x(system.size(), 0.0);
        const auto result = s.solve(system, x);
        EXPECT_TRUE(result.converged);
        EXPECT_LT(relativeResidual(system, x), 1e-7);
        return result.iterations;
    };
    const int byDefault = iterationsWith(head), overWholeStencil = iterationsWith(wholeStencil);
    std::cout << "CG iterations: default " << byDefault << ", aggregates over the whole stencil " << overWholeStencil
              << "\n";
    EXPECT_LT(byDefault, 0.8 * overWholeStencil);
}

TEST(pressureSolver, unknownPreconditionerNamesTheChoices)
{
    try
    {
        pressure::pressureSolver s(dictionary::parse(
            "solvers:\n  p:\n    solver: CG\n    preconditioner:\n      type: RILU\n", "system/mpsSolution"));
        FAIL() << "no error";
    }
    catch (const inputError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("system/mpsSolution:5:"), std::string::npos) << what;
        EXPECT_NE(what.find("RILUK"), std::string::npos) << what;
    }
}

// A kept preconditioner serves solves whose rows are the same particles, up to maxSteps of them;
// every solve still reaches the tolerance in its true residual. Other rows get a new one.
TEST(pressureSolver, keepsThePreconditionerWhileTheRowsAreTheSameParticles)
{
    for (const std::string type : {"MueLu", "RELAXATION"})
    {
        pressure::pressureSolver s(dictionary::parse(
            "solvers:\n  p:\n    solver: CG\n    tolerance: 1e-10\n    maxIter: 2000\n    preconditioner:\n"
            "      type: "
                + type + "\n      reuse: {maxSteps: 3, iterationGrowth: 100}\n",
            "mpsSolution"));
        std::vector<int> ages;
        for (int step = 0; step < 5; ++step)
        {
            neighbourList list;
            const auto system = hydrostaticLikeSystem(list, 0.3 * step, step);
            std::vector<double> x(system.size(), 0.0);
            const auto result = s.solve(system, x);
            EXPECT_TRUE(result.converged) << type << " step " << step;
            EXPECT_LT(relativeResidual(system, x), 1e-9) << type << " step " << step;
            ages.push_back(result.preconditionerAge);
        }
        EXPECT_EQ(ages, (std::vector<int>{0, 1, 2, 0, 1})) << type;

        // One particle fewer: the rows are other particles, so a new preconditioner.
        neighbourList list;
        auto system = hydrostaticLikeSystem(list, 1.5, 0);
        system.rowIds.back() = -1;
        std::vector<double> x(system.size(), 0.0);
        EXPECT_EQ(s.solve(system, x).preconditionerAge, 0) << type;
    }
}

// Entries assembled into the solver's own storage are the matrix it solves with, not a copy; the
// solution is the same, bit for bit, as from a system assembled into plain vectors.
TEST(pressureSolver, solvesASystemAssembledIntoItsStorage)
{
    const std::string text = "solvers:\n  p:\n    solver: CG\n    tolerance: 1e-10\n    preconditioner:\n"
                             "      type: MueLu\n";
    pressure::pressureSolver a(dictionary::parse(text, "mpsSolution")), b(dictionary::parse(text, "mpsSolution"));
    neighbourList list;
    const auto plain = hydrostaticLikeSystem(list);
    auto storage = b.newEntryStorage();
    const auto kept = hydrostaticLikeSystem(list, 0.0, 0, storage);
    EXPECT_EQ(kept.columns.data(), storage->columns());
    EXPECT_EQ(kept.values.data(), storage->values());
    ASSERT_EQ(plain.values.size(), kept.values.size());
    for (std::size_t k = 0; k < plain.values.size(); ++k) ASSERT_EQ(plain.values[k], kept.values[k]);
    std::vector<double> x(plain.size(), 0.0), y(kept.size(), 0.0);
    a.solve(plain, x);
    const auto result = b.solve(kept, y);
    EXPECT_TRUE(result.converged);
    EXPECT_EQ(x, y);
}

// The entry arrays are kept across steps: the one the preconditioner's matrix holds is not written
// over, and one that no matrix holds any more is used again (the steps' systems are solved as if
// each had arrays of its own).
TEST(pressureSolver, usesItsEntryArraysAgainOnceNoMatrixHoldsThem)
{
    const std::string text = "solvers:\n  p:\n    solver: CG\n    tolerance: 1e-10\n    preconditioner:\n"
                             "      type: MueLu\n      reuse: {maxSteps: 3}\n";
    pressure::pressureSolver pooled(dictionary::parse(text, "mpsSolution"));
    pressure::pressureSolver plainSolver(dictionary::parse(text, "mpsSolution"));
    neighbourList list;
    std::vector<const double*> arrays;
    for (int step = 0; step < 4; ++step)
    {
        const double drift = 0.1 * step;
        const auto system = hydrostaticLikeSystem(list, drift, 0, pooled.newEntryStorage());
        const auto plain = hydrostaticLikeSystem(list, drift);
        arrays.push_back(system.values.data());
        std::vector<double> x(system.size(), 0.0), y(plain.size(), 0.0);
        EXPECT_TRUE(pooled.solve(system, x).converged);
        plainSolver.solve(plain, y);
        EXPECT_EQ(x, y) << "step " << step;
    }
    // Step 1 is assembled while the preconditioner holds step 0's matrix; from then on that one and
    // step 1's are used in turn (the preconditioner is kept, so it holds step 0's until it is rebuilt).
    EXPECT_NE(arrays[1], arrays[0]);
    EXPECT_EQ(arrays[2], arrays[1]);
    EXPECT_EQ(arrays[3], arrays[1]);
}

TEST(pressureSolver, rejectsANegativeReuseCount)
{
    EXPECT_THROW(
        pressure::pressureSolver(dictionary::parse(
            "solvers:\n  p:\n    preconditioner:\n      type: MueLu\n      reuse: {maxSteps: -1}\n", "mpsSolution")),
        inputError);
}

// defectCorrections: the Laplacian's matrix is not the divergence of the corrected gradient, so one
// solve leaves the corrected velocities a divergence the source did not ask for (on a disordered
// block, more than a third of <div u*>); each correction towards -D G p + c p = b takes more of it
// out. defectCorrections: 0 reports and changes nothing. A source that sees no velocity, or a
// negative count, is an input error.
TEST(projection, defectCorrectionsTakeOutTheDivergenceOneSolveLeaves)
{
    const double l0 = 0.01, dt = 1e-3;
    const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);
    struct projected
    {
        pressure::projection::defectReport defect;
        particles p;
    };
    const auto project = [&](const std::string& corrections, const std::string& laplacianType = "standard")
    {
        particles p = test::squareLattice(24, 18, l0);
        std::mt19937 random(7);
        std::uniform_real_distribution<double> jitter(-0.15 * l0, 0.15 * l0), noise(-0.02, 0.02);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            p.position[i] += vector(jitter(random), jitter(random));
            const vector& x = p.position[i];
            p.velocity[i] =
                vector(0.1 * std::sin(12.0 * x.x()) + noise(random), 0.1 * std::cos(9.0 * x.y()) + noise(random));
        }
        neighbourList list;
        list.build(p.position, disc.largestRadius());
        const dictionary schemes =
            dictionary::parse("gradient:\n  type: corrected\nfreeSurface:\n  type: numberDensity\n  beta: 0.97\n"
                              "pressurePoisson:\n  configuration: startOfStep\n  source: mixed\n  mixedTimeScale: 0.1\n"
                              "  clipNegativePressure: false\n"
                                  + corrections,
                              "system/mpsSchemes");
        const auto laplacian = laplacianModel::New(
            dictionary::parse("laplacian:\n  type: " + laplacianType + "\n", "system/mpsSchemes"), disc);
        const auto criterion = freeSurface::freeSurfaceCriterion::New(schemes.subDict("freeSurface"), l0);
        const std::string solver = laplacian->symmetric() ? "CG" : "GMRES";
        pressure::projection projection(
            schemes, disc, *laplacian, *criterion,
            std::make_unique<pressure::pressureSolver>(
                dictionary::parse("solvers:\n  p:\n    solver: " + solver
                                      + "\n    tolerance: 1e-12\n    preconditioner:\n      type: RELAXATION\n",
                                  "mpsSolution")),
            1000.0);
        phaseTimers timers;
        projection.apply(p, list, list, dt, 0.0, timers);
        return projected{projection.lastDefect(), std::move(p)};
    };
    const projected plain = project(""), report = project("  defectCorrections: 0\n"),
                    corrected = project("  defectCorrections: 3\n");
    EXPECT_TRUE(plain.defect.left.empty());
    EXPECT_EQ(report.p.velocity, plain.p.velocity);
    EXPECT_EQ(report.p.position, plain.p.position);
    EXPECT_EQ(report.p.pressure, plain.p.pressure);
    ASSERT_EQ(report.defect.left.size(), 1u);
    const auto& defect = corrected.defect.left;
    ASSERT_EQ(defect.size(), 4u);
    EXPECT_EQ(report.defect.left[0], defect[0]);
    EXPECT_GT(defect[0], 0.35 * corrected.defect.start);
    for (std::size_t k = 1; k < defect.size(); ++k) EXPECT_LT(defect[k], defect[k - 1]) << "correction " << k;
    std::cout << "<div u*> " << corrected.defect.start << " 1/s; divergence defect [1/s]: " << defect[0] << ", "
              << defect[1] << ", " << defect[2] << ", " << defect[3] << "\n";

    // The least-squares Laplacian (exact for a quadratic on these stencils) is nearer the divergence
    // of the corrected gradient: one solve leaves less.
    const projected leastSquares = project("  defectCorrections: 0\n", "leastSquares");
    EXPECT_LT(leastSquares.defect.left[0], report.defect.left[0]);
    std::cout << "least-squares Laplacian: <div u*> " << leastSquares.defect.start << " 1/s; left "
              << leastSquares.defect.left[0] << "\n";

    const laplacianModels::standard laplacian(dictionary::parse("", "system/mpsSchemes"), disc);
    const auto criterion = freeSurface::freeSurfaceCriterion::New(
        dictionary::parse("type: numberDensity\nbeta: 0.97\n", "freeSurface"), l0);
    const auto errorOf = [&](const std::string& pressurePoisson)
    {
        return test::inputErrorOf(
            [&]
            {
                pressure::projection(dictionary::parse("pressurePoisson:\n" + pressurePoisson, "system/mpsSchemes"),
                                     disc, laplacian, *criterion, nullptr, 1000.0);
            });
    };
    const std::string negative = errorOf("  source: mixed\n  defectCorrections: -1\n");
    EXPECT_NE(negative.find("expected a count >= 0"), std::string::npos) << negative;
    const std::string blind = errorOf("  defectCorrections: 1\n");
    EXPECT_NE(blind.find("needs a source that sees the velocity"), std::string::npos) << blind;

    // CG cannot solve the nonsymmetric matrix of the least-squares Laplacian
    const dictionary leastSquaresSchemes = dictionary::parse("laplacian:\n  type: leastSquares\n", "system/mpsSchemes");
    const auto leastSquaresLaplacian = laplacianModel::New(leastSquaresSchemes, disc);
    const std::string cg = test::inputErrorOf(
        [&]
        {
            pressure::projection(leastSquaresSchemes, disc, *leastSquaresLaplacian, *criterion,
                                 std::make_unique<pressure::pressureSolver>(
                                     dictionary::parse("solvers:\n  p:\n    solver: CG\n", "mpsSolution")),
                                 1000.0);
        });
    EXPECT_NE(cg.find("system/mpsSchemes:2:"), std::string::npos) << cg;
    EXPECT_NE(cg.find("set solvers.p.solver to GMRES or BiCGStab"), std::string::npos) << cg;
}
