// Wave makers and damping (constant/waveProperties): linear theory against the reference table,
// the paddle follows its prescribed motion exactly, bad paddle files name the line.
#include "boundary/absorption/dampingZone/dampingZone.H"
#include "boundary/waveMaker/paddleFile/paddleFile.H"
#include "boundary/waveMaker/solitary/solitary.H"
#include "boundary/waveMaker/waveTheory/waveTheory.H"
#include "io/dictionary.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace mps;

namespace
{

constexpr double g = 9.81;

std::filesystem::path scratch(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("mpsWaveMakerTest." + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "constant");
    return dir;
}

//- A 3 x 10 paddle region "paddle" (walls) beside a fluid block, l0 = 0.01
particles flume()
{
    particles p;
    p.regionNames = {"water", "paddle"};
    std::int64_t id = 0;
    for (int j = 0; j < 10; ++j)
    {
        for (int i = 0; i < 3; ++i) p.append(vector(0.005 + 0.01 * i, 0.005 + 0.01 * j), particleType::wall, id++, 1);
        for (int i = 3; i < 8; ++i) p.append(vector(0.005 + 0.01 * i, 0.005 + 0.01 * j), particleType::fluid, id++, 0);
    }
    return p;
}

} // namespace

// k, H/S of piston and flap against test/data/piston_wavemaker_transfer.csv (8 decimals).
TEST(waveTheory, matchesReferenceTable)
{
    std::ifstream in(std::string(MPS_TEST_DATA_DIR) + "/piston_wavemaker_transfer.csv");
    ASSERT_TRUE(in);
    std::string line;
    int rows = 0;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        std::vector<std::string> cell;
        std::stringstream s(line);
        for (std::string c; std::getline(s, c, ',');) cell.push_back(c);
        ASSERT_EQ(cell.size(), 7u) << line;
        const double kh = std::stod(cell[4]);
        EXPECT_NEAR(waveTheory::pistonTransfer(kh), std::stod(cell[5]), 2e-8) << line;
        EXPECT_NEAR(waveTheory::flapTransfer(kh), std::stod(cell[6]), 2e-8) << line;
        if (!cell[0].empty())
        {
            const double k = waveTheory::waveNumber(std::stod(cell[0]), std::stod(cell[1]), g);
            EXPECT_NEAR(k, std::stod(cell[2]), 2e-8) << line;
        }
        ++rows;
    }
    EXPECT_EQ(rows, 13);
    // Deep water, where cosh 2kh overflows: the limits 2 and 2 (1 - 1/kh), continuous at kh = 300
    for (const double kh : {299.0, 301.0, 500.0, 1e4})
    {
        EXPECT_NEAR(waveTheory::pistonTransfer(kh), 2.0, 1e-12) << kh;
        EXPECT_NEAR(waveTheory::flapTransfer(kh), 2.0 * (1.0 - 1.0 / kh), 1e-12) << kh;
    }
}

TEST(waveMaker, regularSignalRampAndRate)
{
    const regularSignal s(0.02, 1.2, 2.4);
    EXPECT_EQ(s.value(0.0), 0.0);
    EXPECT_EQ(s.rate(0.0), 0.0);
    // After the ramp: the full sine.
    EXPECT_NEAR(s.value(3.0), 0.02 * std::sin(2 * M_PI * 3.0 / 1.2), 1e-15);
    // The rate is the derivative of the value, in and after the ramp.
    for (const double t : {0.3, 1.1, 2.39, 2.41, 4.0})
    {
        const double h = 1e-6;
        EXPECT_NEAR(s.rate(t), (s.value(t + h) - s.value(t - h)) / (2 * h), 1e-8) << "t = " << t;
    }
}

// Goring: the paddle speed is c eta/(h + eta) along the motion and the total stroke sqrt(16 H h / 3).
TEST(waveMaker, solitarySignalFollowsGoring)
{
    const double H = 0.05, h = 0.25;
    const solitarySignal s(H, h, g);
    for (double t = 0.1; t < s.duration(); t += 0.137)
    {
        EXPECT_NEAR(s.rate(t), s.odeRate(s.value(t), t), 1e-6) << "t = " << t;
        const double dt = 1e-6;
        EXPECT_NEAR(s.rate(t), (s.value(t + dt) - s.value(t - dt)) / (2 * dt), 1e-6) << "t = " << t;
    }
    EXPECT_NEAR(s.value(s.duration()), std::sqrt(16.0 * H * h / 3.0), 0.01 * std::sqrt(16.0 * H * h / 3.0));
    EXPECT_EQ(s.value(s.duration() + 1.0), s.value(s.duration()));
}

TEST(waveMaker, paddleFileInterpolatesAndNamesBadLines)
{
    const auto dir = scratch("file");
    {
        std::ofstream f(dir / "constant/paddle.dat");
        f << "# t [s]  X [m]\n0 0\n\n1.0 0.1   # comment\n2.0 -0.1\n";
    }
    const tableSignal s(dir / "constant/paddle.dat");
    EXPECT_DOUBLE_EQ(s.value(0.5), 0.05);
    EXPECT_DOUBLE_EQ(s.value(1.5), 0.0);
    EXPECT_DOUBLE_EQ(s.rate(1.5), -0.2);
    EXPECT_DOUBLE_EQ(s.value(5.0), -0.1);
    EXPECT_EQ(s.rate(5.0), 0.0);

    auto expectError = [&](const std::string& text, const std::string& expected)
    {
        {
            std::ofstream f(dir / "constant/bad.dat");
            f << text;
        }
        try
        {
            tableSignal bad(dir / "constant/bad.dat");
            ADD_FAILURE() << "no error for:\n" << text;
        }
        catch (const inputError& e)
        {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    };
    expectError("0 0\n0.1 0.01\n0.2 abc\n", "bad.dat:3: expected two numbers");
    expectError("0 0\n0.1 0.01 7\n", "bad.dat:2: expected two numbers");
    expectError("# header\n0 0\n0.2 0.01\n0.1 0.02\n", "bad.dat:4: time 0.1");
    expectError("0 0\n", "at least two rows");
}

// The paddle particles sit exactly where the motion puts them, with its velocity; fluid is untouched.
TEST(waveMaker, pistonFollowsPrescribedMotion)
{
    const auto dir = scratch("piston");
    const auto d = dictionary::parse(
        "waveMaker: {type: piston, paddle: paddle, waveHeight: 0.03, wavePeriod: 1.0, waterDepth: 0.1}\n",
        "waveProperties");
    particles p = flume();
    const particles rest = p;
    auto maker = waveMaker::New(d, {dir, p, 0.0, g, 0.01, "0"});
    ASSERT_TRUE(maker);
    for (const double t : {0.25, 1.3, 2.7})
    {
        maker->move(p, t);
        const double X = maker->signal().value(t), V = maker->signal().rate(t);
        EXPECT_NE(X, 0.0);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.region[i] == 1)
            {
                EXPECT_EQ(p.position[i].x(), rest.position[i].x() + X);
                EXPECT_EQ(p.position[i].y(), rest.position[i].y());
                EXPECT_EQ(p.velocity[i], vector(V, 0.0));
            }
            else
            {
                EXPECT_EQ(p.position[i], rest.position[i]);
            }
        }
    }
    // Stroke from the transfer function: H/S at kh.
    const double kh = waveTheory::waveNumber(1.0, 0.1, g) * 0.1;
    EXPECT_NEAR(maker->signal().value(2.25), 0.5 * 0.03 / waveTheory::pistonTransfer(kh), 1e-12);

    // A restart from a displaced paddle continues the same motion.
    auto again = waveMaker::New(d, {dir, p, 2.7, g, 0.01, "0"});
    particles q = p;
    again->move(q, 3.1);
    maker->move(p, 3.1);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR((q.position[i] - p.position[i]).norm(), 0.0, 1e-15);
}

TEST(waveMaker, flapRotatesAboutItsHinge)
{
    const auto dir = scratch("flap");
    const auto d = dictionary::parse("waveMaker: {type: flap, paddle: paddle, waveHeight: 0.02, wavePeriod: 1.0,\n"
                                     "  waterDepth: 0.1, hinge: [0.03, 0], rampTime: 0}\n",
                                     "waveProperties");
    particles p = flume();
    const particles rest = p;
    auto maker = waveMaker::New(d, {dir, p, 0.0, g, 0.01, "0"});
    const vector hinge(0.03, 0.0);
    const double t = 0.25; // quarter period: full stroke towards +x
    maker->move(p, t);
    const double stroke = 0.02 / waveTheory::flapTransfer(waveTheory::waveNumber(1.0, 0.1, g) * 0.1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.region[i] != 1) continue;
        // Rigid rotation: distances to the hinge kept; the still-water level moves by S/2 per unit depth.
        EXPECT_NEAR((p.position[i] - hinge).norm(), (rest.position[i] - hinge).norm(), 1e-14);
        const vector r = p.position[i] - hinge;
        const vector r0 = rest.position[i] - hinge;
        const double angle = std::atan2(r0.y(), r0.x()) - std::atan2(r.y(), r.x());
        EXPECT_NEAR(angle, std::atan(0.5 * stroke / 0.1), 1e-12);
        // Velocity of a rigid rotation: perpendicular to the arm.
        EXPECT_NEAR(p.velocity[i].dot(r), 0.0, 1e-14);
    }
}

TEST(waveMaker, unknownPaddleRegionIsAnError)
{
    const auto d = dictionary::parse(
        "waveMaker: {type: piston, paddle: padle, waveHeight: 0.03, wavePeriod: 1.0, waterDepth: 0.1}\n",
        "waveProperties");
    particles p = flume();
    try
    {
        waveMaker::New(d, {".", p, 0.0, g, 0.01, "0"});
        FAIL() << "no error";
    }
    catch (const inputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("no region 'padle'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("paddle"), std::string::npos) << e.what();
    }
}

// The paddle's travel against the bed behind it: a bed that ends short of where the piston goes
// back to is an error naming both; one that runs on past it passes, and the log gives the travel.
TEST(waveMaker, bedBehindThePaddleIsCheckedAgainstItsTravel)
{
    const auto d = dictionary::parse(
        "waveMaker: {type: piston, paddle: paddle, waveHeight: 0.03, wavePeriod: 1.0, waterDepth: 0.1, rampTime: 0}\n",
        "waveProperties");
    // S/2 of this wave: the face goes back to x = 0.025 - S/2
    const double halfStroke = 0.5 * 0.03 / waveTheory::pistonTransfer(waveTheory::waveNumber(1.0, 0.1, g) * 0.1);
    const auto withBedFrom = [](double start)
    {
        particles p = flume();
        p.regionNames.push_back("bed");
        std::int64_t id = std::int64_t(p.size());
        for (double x = 0.075; x >= start; x -= 0.01) p.append(vector(x, -0.005), particleType::wall, id++, 2);
        return p;
    };
    {
        particles p = withBedFrom(0.025 - halfStroke - 0.02);
        auto maker = waveMaker::New(d, {".", p, 0.0, g, 0.01, "0", 3.0});
        EXPECT_NE(maker->description().find("over the run to 3 s its signal X goes from -"), std::string::npos)
            << maker->description();
    }
    particles p = withBedFrom(0.025 - halfStroke + 0.02);
    try
    {
        waveMaker::New(d, {".", p, 0.0, g, 0.01, "0", 3.0});
        FAIL() << "no error";
    }
    catch (const inputError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("keyword 'paddle': the paddle 'paddle' goes back to x = "), std::string::npos) << what;
        EXPECT_NE(what.find("but the bed under the water ends at x = "), std::string::npos) << what;
    }
    // Not checked without an end time (a unit's own flume), nor at a restart
    EXPECT_NO_THROW(waveMaker::New(d, {".", p, 0.0, g, 0.01, "0"}));
}

TEST(dampingZone, smoothProfileAndImplicitRelaxation)
{
    const absorptions::dampingZone zone(5.0, 7.0, 10.0);
    EXPECT_EQ(zone.profile(4.9), 0.0);
    EXPECT_DOUBLE_EQ(zone.profile(6.0), 0.5);
    EXPECT_EQ(zone.profile(8.0), 1.0);
    EXPECT_NEAR(zone.profile(5.0 + 1e-4), 0.0, 1e-8); // starts with zero slope
    EXPECT_EQ(zone.factor(4.0, 0.01), 1.0);
    EXPECT_DOUBLE_EQ(zone.factor(7.5, 0.01), 1.0 / 1.1);
    // Stable for any dt: the factor stays in (0, 1].
    EXPECT_GT(zone.factor(7.5, 1e6), 0.0);
}
