// The communicator, Zoltan2's partition, the migration of particles and the halo, on the ranks of
// the run (1 to 4).
#include "core/blowUp.H"
#include "core/particles.H"
#include "parallel/communicator.H"
#include "parallel/particleDistribution.H"
#include "parallel/zoltan2Partition.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace mps;
using namespace mps::parallel;

namespace
{

communicator world() { return communicator::world(); }

//- A lattice of nx x ny particles of spacing l0, ids 0.., each rank holding a contiguous block of
//  them by index (as a start from a file does before the first partition)
particles latticeBlock(const communicator& comm, int nx, int ny, scalar l0)
{
    particles p;
    const std::int64_t n = std::int64_t(nx) * ny;
    const std::int64_t first = n * comm.rank() / comm.size(), last = n * (comm.rank() + 1) / comm.size();
    for (std::int64_t k = first; k < last; ++k)
    {
        const vector x(l0 * double(k % nx), l0 * double(k / nx));
        p.append(x, k % 7 == 0 ? particleType::wall : particleType::fluid, k, 0);
    }
    p.addField<scalar>("label");
    p.addField<vector>("shift");
    return p;
}

//- Every rank's owned particles: id -> position
std::map<std::int64_t, vector> gatherOwned(const communicator& comm, const particles& p, std::size_t owned)
{
    byteBuffer mine;
    for (std::size_t i = 0; i < owned; ++i)
    {
        pack(mine, p.id[i]);
        pack(mine, p.position[i].data(), nDim);
    }
    std::map<std::int64_t, vector> all;
    for (const byteBuffer& part : comm.allGather(mine))
    {
        unpacker in(part);
        while (!in.done())
        {
            const auto id = in.read<std::int64_t>();
            vector x;
            in.read(x.data(), nDim);
            EXPECT_TRUE(all.emplace(id, x).second) << "particle " << id << " owned twice";
        }
    }
    return all;
}

scalar labelOf(std::int64_t id) { return 0.5 + double(id); }

} // namespace

TEST(communicator, reductionsScanAndGather)
{
    const communicator comm = world();
    const int r = comm.rank(), n = comm.size();
    EXPECT_EQ(comm.sum(std::int64_t(r + 1)), std::int64_t(n) * (n + 1) / 2);
    EXPECT_EQ(comm.max(double(r)), double(n - 1));
    EXPECT_EQ(comm.min(double(r) + 3.0), 3.0);
    EXPECT_EQ(comm.any(r == n - 1), true);
    EXPECT_EQ(comm.any(false), false);
    EXPECT_EQ(comm.exclusiveSum(std::int64_t(r + 1)), std::int64_t(r) * (r + 1) / 2);
    const std::vector<int> ranks = comm.allGather(r);
    for (int k = 0; k < n; ++k) EXPECT_EQ(ranks[k], k);
    std::vector<double> v{double(r), 1.0};
    comm.sum(v);
    EXPECT_EQ(v[0], n * (n - 1) / 2.0);
    EXPECT_EQ(v[1], double(n));
    std::string text = comm.master() ? "from the master" : "";
    comm.broadcast(text);
    EXPECT_EQ(text, "from the master");
}

TEST(communicator, exchangeSendsEachRankItsBytes)
{
    const communicator comm = world();
    const int r = comm.rank(), n = comm.size();
    // Rank r sends r + 1 copies of the value 10 r + s to rank s, and nothing to itself + 1
    std::vector<byteBuffer> out(n);
    for (int s = 0; s < n; ++s)
    {
        if (n > 1 && s == (r + 1) % n) continue;
        for (int k = 0; k <= r; ++k) pack(out[s], 10 * r + s);
    }
    for (const bool sizesKnown : {false, true})
    {
        std::vector<std::int64_t> inSize(n, 0);
        for (int s = 0; s < n; ++s)
            if (!(n > 1 && r == (s + 1) % n)) inSize[s] = std::int64_t(s + 1) * sizeof(int);
        const std::vector<byteBuffer> in = sizesKnown ? comm.exchange(out, inSize) : comm.exchange(out);
        for (int s = 0; s < n; ++s)
        {
            ASSERT_EQ(std::int64_t(in[s].size()), inSize[s]) << "from rank " << s;
            unpacker reader(in[s]);
            while (!reader.done()) EXPECT_EQ(reader.read<int>(), 10 * s + r);
        }
    }
}

// Zoltan2's boxes tile the plane, and after the migration each rank owns the particles in its box:
// none lost, none twice, the numbers balanced.
TEST(particleDistribution, migrationGivesEachRankTheParticlesInItsBox)
{
    const communicator comm = world();
    const scalar l0 = 0.01;
    const int nx = 90, ny = 40;
    for (const std::string method : {"rcb", "multiJagged"})
    {
        particles p = latticeBlock(comm, nx, ny, l0);
        for (std::size_t i = 0; i < p.size(); ++i) p.fields.get<scalar>("label")[i] = labelOf(p.id[i]);
        particleDistribution dist(comm);
        dist.ownAll(p);
        dist.setDecomposition(zoltan2Partition(comm, p.position, p.size(), method));
        ASSERT_EQ(dist.decomposition().ranks(), comm.size());
        dist.migrate(p);
        EXPECT_EQ(dist.owned(), p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            ASSERT_EQ(dist.decomposition().owner(p.position[i]), comm.rank()) << "particle " << p.id[i];
            // Every field came with the particle
            EXPECT_EQ(p.fields.get<scalar>("label")[i], labelOf(p.id[i]));
            EXPECT_EQ(p.type[i], p.id[i] % 7 == 0 ? particleType::wall : particleType::fluid);
            EXPECT_EQ(p.position[i], vector(l0 * double(p.id[i] % nx), l0 * double(p.id[i] / nx)));
        }
        const auto all = gatherOwned(comm, p, dist.owned());
        EXPECT_EQ(all.size(), std::size_t(nx) * ny) << method;
        const double mean = double(nx * ny) / comm.size();
        EXPECT_LE(double(comm.max(std::int64_t(p.size()))), 1.1 * mean) << method;
        // A point anywhere, inside the region or far out of it, has exactly one owner.
        for (const vector& x : {vector(-1.0, -1.0), vector(5.0, 0.2), vector(0.3, 9.0), vector(0.45, 0.195)})
        {
            int owners = 0;
            for (int r = 0; r < comm.size(); ++r) owners += dist.decomposition().boxOf(r).contains(x);
            EXPECT_EQ(owners, 1) << x.transpose();
        }
    }
}

// The halo holds exactly the other ranks' particles within the width of this rank's box, so every
// particle within the width of an owned one is here; updateHalo gives the copies their owners'
// values, of every field or of one array.
TEST(particleDistribution, haloHoldsTheNeighboursOfEveryOwnedParticle)
{
    const communicator comm = world();
    const scalar l0 = 0.01, width = 3.1 * l0 + 0.2 * l0;
    const int nx = 80, ny = 30;
    particles p = latticeBlock(comm, nx, ny, l0);
    particleDistribution dist(comm);
    dist.ownAll(p);
    dist.setDecomposition(zoltan2Partition(comm, p.position, p.size(), "rcb"));
    dist.migrate(p);
    dist.buildHalo(p, width);
    ASSERT_EQ(p.size(), dist.owned() + dist.haloSize());
    EXPECT_EQ(dist.haloSize() > 0, comm.parallel());

    const auto all = gatherOwned(comm, p, dist.owned());
    std::set<std::int64_t> expected, held;
    const box& mine = dist.decomposition().boxOf(comm.rank());
    std::set<std::int64_t> ownedHere(p.id.begin(), p.id.begin() + std::ptrdiff_t(dist.owned()));
    for (const auto& [id, x] : all)
        if (!ownedHere.count(id) && mine.squaredDistance(x) < width * width) expected.insert(id);
    for (std::size_t i = dist.owned(); i < p.size(); ++i) EXPECT_TRUE(held.insert(p.id[i]).second) << p.id[i];
    EXPECT_EQ(held, expected);
    // Brute force: every particle within the width of an owned one is on this rank.
    std::set<std::int64_t> here(p.id.begin(), p.id.end());
    for (std::size_t i = 0; i < dist.owned(); ++i)
        for (const auto& [id, x] : all)
        {
            if ((x - p.position[i]).norm() < width)
            {
                ASSERT_TRUE(here.count(id)) << id << " near " << p.id[i];
            }
        }

    // Owners set values; the copies get them
    auto& label = p.fields.get<scalar>("label");
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const bool own = i < dist.owned();
        label[i] = own ? labelOf(p.id[i]) : -1.0;
        p.pressure[i] = own ? 2.0 * labelOf(p.id[i]) : -1.0;
        p.velocity[i] = own ? vector(p.id[i], -p.id[i]) : vector::Zero();
    }
    dist.updateHalo(p);
    std::vector<std::int64_t> row(p.size(), -1);
    for (std::size_t i = 0; i < dist.owned(); ++i) row[i] = 1000 + p.id[i];
    dist.updateHalo(row);
    for (std::size_t i = dist.owned(); i < p.size(); ++i)
    {
        EXPECT_EQ(label[i], labelOf(p.id[i]));
        EXPECT_EQ(p.pressure[i], 2.0 * labelOf(p.id[i]));
        EXPECT_EQ(p.velocity[i], vector(p.id[i], -p.id[i]));
        EXPECT_EQ(row[i], 1000 + p.id[i]);
    }
}

// Particles moving across the edges of the sub-domains, the halo dropped, the movers migrated and
// the halo built again each time: no particle lost or doubled, each on the rank of its box, and
// their values with them.
TEST(particleDistribution, particlesMovingAcrossSubDomainEdges)
{
    const communicator comm = world();
    const scalar l0 = 0.01, width = 3.5 * l0;
    const int nx = 60, ny = 30;
    particles p = latticeBlock(comm, nx, ny, l0);
    for (std::size_t i = 0; i < p.size(); ++i) p.fields.get<scalar>("label")[i] = labelOf(p.id[i]);
    particleDistribution dist(comm);
    dist.ownAll(p);
    dist.setDecomposition(zoltan2Partition(comm, p.position, p.size(), "rcb"));
    dist.migrate(p);
    const vector centre(0.3, 0.15);
    std::int64_t moved = 0;
    for (int step = 0; step < 12; ++step)
    {
        dist.buildHalo(p, width);
        // A rigid rotation about the centre by 0.1 rad a step, on the owned particles only
        for (std::size_t i = 0; i < dist.owned(); ++i)
        {
            const vector r = p.position[i] - centre;
            const scalar c = std::cos(0.1), s = std::sin(0.1);
            p.position[i] = centre + vector(c * r[0] - s * r[1], s * r[0] + c * r[1]);
        }
        // Out of their boxes now: the halo, built again without migrating, still holds every
        // particle within the width of an owned one
        dist.dropHalo(p);
        dist.buildHalo(p, width);
        {
            const auto all = gatherOwned(comm, p, p.owned());
            const std::set<std::int64_t> here(p.id.begin(), p.id.end());
            std::int64_t missing = 0;
            for (std::size_t i = 0; i < p.owned(); ++i)
                for (const auto& [id, x] : all) missing += (x - p.position[i]).norm() < width && !here.count(id);
            ASSERT_EQ(missing, 0) << "step " << step;
        }
        dist.dropHalo(p);
        moved += comm.sum(std::int64_t(dist.migrate(p)));
        ASSERT_EQ(dist.totalOwned(), std::int64_t(nx) * ny) << "step " << step;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            ASSERT_EQ(dist.decomposition().owner(p.position[i]), comm.rank());
            ASSERT_EQ(p.fields.get<scalar>("label")[i], labelOf(p.id[i]));
        }
    }
    const auto all = gatherOwned(comm, p, dist.owned());
    EXPECT_EQ(all.size(), std::size_t(nx) * ny);
    if (comm.parallel())
    {
        EXPECT_GT(moved, 0);
    }
    // 12 steps of 0.1 rad: each particle is where the rotation by 1.2 rad puts it
    for (const auto& [id, x] : all)
    {
        const vector r0 = vector(l0 * double(id % nx), l0 * double(id / nx)) - centre;
        const vector r = x - centre;
        EXPECT_NEAR(r.norm(), r0.norm(), 1e-12);
        EXPECT_NEAR(std::atan2(r0[0] * r[1] - r0[1] * r[0], r0.dot(r)), r0.norm() > 1e-9 ? 1.2 : 0.0, 1e-9);
    }
}

// A particle in no box (a NaN position) on one rank is named on every rank, and every rank stops
// (none waits for the others in the exchange).
TEST(particleDistribution, aParticleInNoBoxIsNamed)
{
    const communicator comm = world();
    if (!comm.parallel()) GTEST_SKIP() << "one rank owns everything";
    particles p = latticeBlock(comm, 20, 10, 0.01);
    particleDistribution dist(comm);
    dist.ownAll(p);
    dist.setDecomposition(zoltan2Partition(comm, p.position, p.size(), "rcb"));
    bool threw = false;
    const std::int64_t bad = p.id[0];
    if (comm.master()) p.position[0][0] = std::nan("");
    try
    {
        dist.migrate(p);
    }
    catch (const blowUp& e)
    {
        threw = true;
        EXPECT_EQ(std::string(e.what()).find("on rank 0: particle " + std::to_string(comm.allGather(bad)[0])), 0)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("is in no sub-domain"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(threw);
}
