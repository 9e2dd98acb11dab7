// The field registry of the particles: a field a model adds follows the particles (append,
// reorder, copy), and a restart field comes back from the particle file as it was written.
#include "core/particles.H"
#include "io/particleFile.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <filesystem>

using namespace mps;

TEST(fieldRegistry, aModelsFieldFollowsTheParticles)
{
    particles p = test::squareLattice(4, 3, 0.01);
    auto& shift = p.addField<vector>("shift");
    auto& tag = p.addField<std::int32_t>("tag");
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        shift[i] = vector(double(p.id[i]), -double(p.id[i]));
        tag[i] = std::int32_t(10 * p.id[i]);
    }
    p.append(vector(1.0, 1.0), particleType::fluid, 99, 0);
    ASSERT_EQ(p.fields.get<vector>("shift").size(), p.size());
    EXPECT_EQ(p.fields.get<vector>("shift").back(), vector::Zero()) << "an appended particle starts at zero";

    // Reversed, and the first particle dropped: every field is reordered with the particles.
    std::vector<std::int32_t> order;
    for (std::int32_t k = std::int32_t(p.size()) - 1; k > 0; --k) order.push_back(k);
    p.permute(order);
    ASSERT_EQ(p.fields.get<std::int32_t>("tag").size(), p.size());
    EXPECT_EQ(p.id.front(), 99);
    EXPECT_EQ(p.fields.get<vector>("shift").front(), vector::Zero());
    for (std::size_t i = 1; i < p.size(); ++i)
    {
        EXPECT_EQ(p.fields.get<vector>("shift")[i].x(), double(p.id[i]));
        EXPECT_EQ(p.fields.get<std::int32_t>("tag")[i], 10 * p.id[i]);
    }

    // A copy is a deep copy; assigning it back keeps the field's storage where it was.
    particles copy = p;
    copy.fields.get<vector>("shift")[0] = vector(-7.0, 7.0);
    EXPECT_NE(p.fields.get<vector>("shift")[0], copy.fields.get<vector>("shift")[0]);
    const std::vector<vector>* storage = &p.fields.get<vector>("shift");
    p = copy;
    EXPECT_EQ(&p.fields.get<vector>("shift"), storage);
    EXPECT_EQ(p.fields.get<vector>("shift")[0], vector(-7.0, 7.0));

    EXPECT_THROW(p.addField<scalar>("shift"), std::logic_error) << "the same name with another value type";
    EXPECT_THROW(p.fields.get<scalar>("noSuchField"), std::logic_error);
}

TEST(fieldRegistry, restartFieldsComeBackFromTheFileOthersStartAtZero)
{
    particles p = test::squareLattice(3, 3, 0.01);
    auto& state = p.addField<scalar>("state", {.written = false, .restart = true});
    auto& output = p.addField<scalar>("output");
    auto& hidden = p.addField<scalar>("hidden", {.written = false});
    for (std::size_t i = 0; i < p.size(); ++i) state[i] = output[i] = hidden[i] = 0.5 + double(i);
    const auto dir = std::filesystem::temp_directory_path() / "mpsUnitTest_fieldRegistry";
    std::filesystem::create_directories(dir);
    const std::vector<std::string> none;
    writeParticleFile(dir / "particles.vtp", p, particleFileInfo{0.01, vector(-1, -1), vector(1, 1), 0.0}, &none);

    particleFileInfo info;
    particles q = readParticleFile(dir / "particles.vtp", info);
    EXPECT_TRUE(q.fields.found("state")) << "a restart field is written even when writeFields leaves it out";
    EXPECT_FALSE(q.fields.found("output")) << "left out by writeFields";
    EXPECT_FALSE(q.fields.found("hidden")) << "not an output field";
    const auto& restarted = q.addField<scalar>("state", {.written = false, .restart = true});
    for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(restarted[i], 0.5 + double(i));

    // A field the file has that the model does not keep over a restart starts at zero.
    writeParticleFile(dir / "particles.vtp", p, particleFileInfo{0.01, vector(-1, -1), vector(1, 1), 0.0});
    particles r = readParticleFile(dir / "particles.vtp", info);
    ASSERT_TRUE(r.fields.find<scalar>("output"));
    EXPECT_EQ((*r.fields.find<scalar>("output"))[2], 2.5) << "read for post-processing";
    const auto& again = r.addField<scalar>("output");
    for (const scalar v : again) EXPECT_EQ(v, 0.0);
    // Fields of the file that no model adds are dropped.
    r.fields.dropUnclaimed();
    EXPECT_TRUE(r.fields.found("output"));
    EXPECT_FALSE(r.fields.found("state"));
    std::filesystem::remove_all(dir);
}
