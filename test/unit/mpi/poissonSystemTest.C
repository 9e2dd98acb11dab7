// The pressure Poisson equation over the ranks of the run: each rank's rows for its own particles,
// its halo copies as columns, the clusters found over all ranks, the system solved together, gives
// the pressures of the serial solve of the whole.
#include "core/particles.H"
#include "io/dictionary.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/standard/standard.H"
#include "parallel/particleDistribution.H"
#include "parallel/zoltan2Partition.H"
#include "pressure/poissonSystem.H"
#include "pressure/pressureSolver.H"
#include "pressure/source/numberDensity/numberDensity.H"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace mps;
using namespace mps::parallel;

namespace
{

const scalar l0 = 0.01;
const kernel::discretisation disc(l0, 2.1, 2.1, 3.1);

//- A tank of water 40 x 20 with a free-surface top row and wall particles around it, and apart
//  from it a floating block 44 x 4 (no free surface: a cluster that needs a reference particle)
//  across the whole width, so that it crosses every sub-domain's edge
particles tankAndFloatingBlock()
{
    particles p;
    std::int64_t id = 0;
    for (int j = -2; j < 20; ++j)
    {
        for (int i = -2; i < 42; ++i)
        {
            const bool wall = i < 0 || i >= 40 || j < 0;
            p.append(vector(i * l0, j * l0), wall ? particleType::wall : particleType::fluid, id++, 0);
            p.freeSurface.back() = j == 19;
        }
    }
    for (int j = 0; j < 4; ++j)
        for (int i = -2; i < 42; ++i) p.append(vector(i * l0, (30 + j) * l0), particleType::fluid, id++, 0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        // A source and densities that vary from particle to particle (distinct: one reference)
        p.numberDensity[i] = disc.numberDensity.n0 * (1.0 + 0.01 * std::sin(0.37 * double(p.id[i])));
        p.position[i].y() += 0.05 * l0 * std::sin(0.11 * double(p.id[i]));
    }
    return p;
}

struct solved
{
    std::map<std::int64_t, scalar> pressure;
    std::size_t referencedClusters = 0;
    std::int64_t rows = 0;
};

solved solve(particles& p, const particleDistribution* distribution, const std::string& preconditioner)
{
    neighbourList list;
    list.build(p.position, disc.largestRadius());
    const dictionary noEntries = dictionary::parse("", "system/mpsSchemes");
    const pressure::poissonSystem system =
        pressure::assemble(p, list, laplacianModels::standard(noEntries, disc),
                           ppeSources::numberDensity(noEntries, disc), 0.45e-9, 1000.0, 1e-3, nullptr, distribution);
    pressure::pressureSolver solver(dictionary::parse("solvers:\n  p:\n    solver: CG\n    tolerance: 1e-12\n    "
                                                      "maxIter: 2000\n    preconditioner:\n      type: "
                                                          + preconditioner + "\n",
                                                      "system/mpsSolution"));
    std::vector<scalar> x(system.size(), 0.0);
    const auto result = solver.solve(system, x);
    EXPECT_TRUE(result.converged) << preconditioner;
    solved s;
    s.referencedClusters = system.referencedClusters;
    const std::size_t owned = distribution ? distribution->owned() : p.size();
    for (std::size_t r = 0; r < system.ownedRows; ++r)
    {
        const std::size_t i = system.particleOf[r];
        EXPECT_LT(i, owned);
        s.pressure[p.id[i]] = system.dirichlet[r] ? 0.0 : x[r];
    }
    s.rows = distribution ? distribution->comm().sum(std::int64_t(system.ownedRows)) : std::int64_t(system.size());
    return s;
}

} // namespace

TEST(distributedPoissonSystem, givesTheSerialPressures)
{
    const communicator comm = communicator::world();
    // The whole on each rank, alone
    particles whole = tankAndFloatingBlock();
    const solved serial = solve(whole, nullptr, "MueLu");
    ASSERT_EQ(serial.referencedClusters, 1u);
    scalar largest = 0.0;
    for (const auto& [id, value] : serial.pressure) largest = std::max(largest, std::abs(value));
    ASSERT_GT(largest, 0.0);

    // The default MueLu (with its coarse solve for several ranks), Ifpack2's relaxation, none
    for (const auto& [method, preconditioner] : {std::pair<std::string, std::string>{"rcb", "MueLu"},
                                                 {"multiJagged", "MueLu"},
                                                 {"rcb", "RELAXATION"},
                                                 {"rcb", "none"}})
    {
        // Each rank a block of it by index, then partitioned, migrated, and its halo
        particles p = tankAndFloatingBlock();
        const std::size_t n = p.size();
        std::vector<std::int32_t> block;
        for (std::size_t i = n * comm.rank() / comm.size(); i < n * (comm.rank() + 1) / comm.size(); ++i)
            block.push_back(std::int32_t(i));
        p.permute(block);
        particleDistribution dist(comm);
        dist.ownAll(p);
        dist.setDecomposition(zoltan2Partition(comm, p.position, p.size(), method));
        dist.migrate(p);
        dist.buildHalo(p, disc.largestRadius() + 0.1 * l0);
        const solved parallel = solve(p, &dist, preconditioner);
        EXPECT_EQ(parallel.rows, std::int64_t(serial.pressure.size())) << method;
        EXPECT_EQ(parallel.referencedClusters, 1u) << method;
        scalar worst = 0.0;
        for (const auto& [id, value] : parallel.pressure)
        {
            ASSERT_TRUE(serial.pressure.count(id)) << id;
            worst = std::max(worst, std::abs(value - serial.pressure.at(id)));
        }
        EXPECT_LT(comm.max(worst), 1e-8 * largest)
            << method << ", " << preconditioner << ": largest pressure " << largest;
    }
}
