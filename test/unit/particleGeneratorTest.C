// mpsParticleGen's geometry: a closed polyline has solid at its closing corner like at its others;
// a fluid region's initial velocity; a curved surface laid by volume.
#include "generation/particleGenerator/particleGenerator.H"
#include "io/particleFile.H"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

using namespace mps;

namespace
{
particles generateFrom(const std::string& name, const std::string& particleDict)
{
    const auto dir = std::filesystem::temp_directory_path() / ("mpsParticleGenTest" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system/particleDict") << particleDict;
    particleFileInfo info;
    particles p = particleGenerator(dir).generate(info);
    std::filesystem::remove_all(dir);
    return p;
}
} // namespace

// A box tank drawn as one polyline back at its first point (0, 0), solid outside: the solid
// particles beyond each of the four corners are as many at (0, 0) as at the others.
TEST(particleGenerator, closedPolylineHasItsClosingCorner)
{
    const particles p = generateFrom("closed", "particleSpacing: 0.005\n"
                                               "fluid:\n  - {name: water, type: box, min: [0, 0], max: [0.1, 0.1]}\n"
                                               "walls:\n  - {name: box, type: polyline, solid: left,\n"
                                               "     points: [[0, 0], [0, 0.1], [0.1, 0.1], [0.1, 0], [0, 0]]}\n");
    std::array<int, 4> corner{};
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] == particleType::fluid) continue;
        const vector& x = p.position[i];
        if (x.x() < 0 && x.y() < 0) ++corner[0];
        if (x.x() < 0 && x.y() > 0.1) ++corner[1];
        if (x.x() > 0.1 && x.y() > 0.1) ++corner[2];
        if (x.x() > 0.1 && x.y() < 0) ++corner[3];
    }
    EXPECT_GT(corner[1], 0);
    EXPECT_EQ(corner[0], corner[1]) << "the closing corner (0, 0) is open";
    EXPECT_EQ(corner[2], corner[1]);
    EXPECT_EQ(corner[3], corner[1]);
}

TEST(particleGenerator, fluidRegionStartsWithItsVelocity)
{
    const particles p = generateFrom("velocity", "particleSpacing: 0.01\n"
                                                 "fluid:\n"
                                                 "  - {name: jet, type: box, min: [0, 0], max: [0.05, 0.02], "
                                                 "velocity: [5, -1]}\n"
                                                 "  - {name: pool, type: box, min: [0.1, 0], max: [0.15, 0.02]}\n");
    ASSERT_EQ(p.size(), 20u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const vector expected = p.position[i].x() < 0.06 ? vector(5, -1) : vector(0, 0);
        EXPECT_EQ(p.velocity[i], expected) << "particle " << i;
    }
}

// A standing wave's surface, 0.2 + a cos(k x) with a = 1.5 l0 over one wavelength: the rows cut the
// cos(k x) mode of the water's height by about a fifth; laid by volume, the mode is the one asked
// within 2 % and the water's volume the polygon's within half a particle. Its flat neighbour on a
// lattice line is left as it is.
TEST(particleGenerator, surfaceByVolumeKeepsACurvedSurfacesShape)
{
    const double l0 = 0.01, a = 0.015, L = 1.2, k = 2.0 * std::numbers::pi / L;
    auto dict = [&](const std::string& surface)
    {
        std::string points = "[[0, 0], [1.2, 0]";
        for (int s = 120; s >= 0; --s)
        {
            const double x = L * s / 120.0;
            points += ", [" + std::to_string(x) + ", " + std::to_string(0.2 + a * std::cos(k * x)) + "]";
        }
        return "particleSpacing: 0.01\nfluid:\n  - {name: wave, type: polygon, surface: " + surface + ", points: "
               + points + "]}\n  - {name: pool, type: box, surface: " + surface + ", min: [1.5, 0], max: [1.7, 0.2]}\n";
    };
    auto measure = [&](const particles& p, double& mode, double& volume, int& pool)
    {
        // The height of each column, as the wave gauges read it on a flat bed: its particles l0
        mode = volume = 0.0;
        pool = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double x = p.position[i].x();
            if (x > L)
            {
                ++pool;
                continue;
            }
            mode += l0 * l0 * std::cos(k * x) * 2.0 / L;
            volume += l0 * l0;
        }
    };
    double mode, volume;
    int pool;
    measure(generateFrom("lattice", dict("lattice")), mode, volume, pool);
    EXPECT_LT(mode, 0.85 * a) << "the rows no longer cut the mode: the test has lost its point";
    measure(generateFrom("volume", dict("volume")), mode, volume, pool);
    EXPECT_NEAR(mode, a, 0.02 * a);
    EXPECT_NEAR(volume, 0.2 * L, 0.5 * l0 * l0);
    EXPECT_EQ(pool, 20 * 20);
}
