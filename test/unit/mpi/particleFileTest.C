// A particle file written by several ranks: each its piece, rank 0 the summary (.pvtp) that
// ParaView opens; read back whole, on any number of ranks, as the particles of all of them.
#include "core/particles.H"
#include "io/particleFile.H"
#include "parallel/communicator.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include <unistd.h>

using namespace mps;
using namespace mps::parallel;

TEST(particlePieces, readBackWholeWithEveryField)
{
    const communicator comm = communicator::world();
    const auto dir = std::filesystem::temp_directory_path() / "mpsParticlePieces";
    std::string name = dir.string() + "_" + std::to_string(::getpid());
    comm.broadcast(name);
    if (comm.master()) std::filesystem::create_directories(name);
    comm.barrier();

    // Rank r holds particles r, r + size, ... of 100, and one halo copy at the end that is not written
    particles p;
    p.regionNames = {"water", "walls"};
    for (int k = comm.rank(); k < 100; k += comm.size())
        p.append(vector(0.01 * k, 0.02 * k), k % 3 ? particleType::fluid : particleType::wall, k, k % 2);
    p.append(vector(-1.0, -1.0), particleType::fluid, 1000, 0);
    auto& shift = p.addField<vector>("shift", {.written = true, .restart = true});
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.pressure[i] = 10.0 * double(p.id[i]);
        p.velocity[i] = vector(p.id[i], 1.0);
        shift[i] = vector(0.5 * double(p.id[i]), 0.0);
    }
    particleFileInfo info;
    info.particleSpacing = 0.01;
    info.domainMin = vector(-2.0, -2.0);
    info.domainMax = vector(3.0, 3.0);
    info.time = 0.25;
    const std::filesystem::path summary = std::filesystem::path(name) / "particles.pvtp";
    writeParticlePiece(summary, p, p.size() - 1, info, comm.rank());
    comm.barrier();
    if (comm.master()) writeParticleSummary(summary, p, info, comm.size());
    comm.barrier();

    particleFileInfo back;
    const particles whole = readParticleFile(summary, back);
    EXPECT_EQ(whole.size(), 100u);
    EXPECT_EQ(back.particleSpacing, 0.01);
    EXPECT_EQ(back.domainMin, info.domainMin);
    EXPECT_EQ(back.domainMax, info.domainMax);
    EXPECT_EQ(back.time, 0.25);
    EXPECT_EQ(whole.regionNames, p.regionNames);
    const auto* shiftBack = whole.fields.find<vector>("shift");
    ASSERT_TRUE(shiftBack);
    std::map<std::int64_t, std::size_t> at;
    for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_TRUE(at.emplace(whole.id[i], i).second);
    for (std::int64_t k = 0; k < 100; ++k)
    {
        ASSERT_TRUE(at.count(k)) << k;
        const std::size_t i = at[k];
        EXPECT_EQ(whole.position[i], vector(0.01 * k, 0.02 * k));
        EXPECT_EQ(whole.velocity[i], vector(k, 1.0));
        EXPECT_EQ(whole.pressure[i], 10.0 * k);
        EXPECT_EQ(whole.type[i], k % 3 ? particleType::fluid : particleType::wall);
        EXPECT_EQ(whole.region[i], k % 2);
        EXPECT_EQ((*shiftBack)[i], vector(0.5 * k, 0.0));
    }
    comm.barrier();
    if (comm.master())
    {
        for (int r = 0; r < comm.size(); ++r) EXPECT_TRUE(std::filesystem::exists(particlePieceFile(summary, r)));
        if (!std::getenv("KEEP")) std::filesystem::remove_all(name);
    }
}
