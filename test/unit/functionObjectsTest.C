// Function objects on synthetic particle motions: overtopping volume exact, splash-back counted once,
// restart history; wave gauge height; pressure probes; incompressibility error and water volume;
// mechanical energy and where it changes.
#include "functionObjects/energy/energy.H"
#include "functionObjects/forces/forces.H"
#include "functionObjects/incompressibility/incompressibility.H"
#include "functionObjects/overtopping/overtopping.H"
#include "functionObjects/pressureProbes/pressureProbes.H"
#include "functionObjects/runUp/runUp.H"
#include "functionObjects/waveGauges/waveGauges.H"
#include "generation/particleGenerator/particleGenerator.H"
#include "inputErrorOf.H"
#include "io/dictionary.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace mps;

namespace
{
constexpr double l0 = 0.01;

//- The numbers of the last data row of a function object's log
std::vector<double> lastRow(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#') last = line;
    std::vector<double> values;
    std::istringstream row(last);
    for (double x; row >> x;) values.push_back(x);
    return values;
}
} // namespace

// Ten particles jump the crest at x = 1, y = 0.3; two pass below the crest (through a leak), one
// crosses, falls back and crosses again: 11 particles, 11 l0^2.
TEST(overtopping, countsEachCrossingParticleOnce)
{
    functionObjects::overtopping counter(vector(1.0, 0.3), +1, l0);
    particles p;
    for (int k = 0; k < 10; ++k) p.append(vector(0.99, 0.31 + 0.01 * k), particleType::fluid, k, 0);
    p.append(vector(0.99, 0.1), particleType::fluid, 10, 0);  // below the crest
    p.append(vector(0.99, 0.35), particleType::fluid, 11, 0); // splashes back
    p.append(vector(0.99, 0.40), particleType::wall, 12, 0);  // not water
    p.append(vector(1.20, 0.20), particleType::fluid, 13, 0); // landward from the start
    counter.update(p, 0.0, 0.0);
    EXPECT_EQ(counter.counted(), 0);

    for (auto& x : p.position) x.x() += 0.02; // everything moves landward
    counter.update(p, 0.1, 0.1);
    EXPECT_EQ(counter.counted(), 11); // 10 + the splasher; not the leak, the wall or particle 13
    p.position[11].x() = 0.9;         // splash back seaward...
    counter.update(p, 0.2, 0.1);
    p.position[11].x() = 1.05; // ...and over again
    counter.update(p, 0.3, 0.1);
    EXPECT_EQ(counter.counted(), 11);
    EXPECT_DOUBLE_EQ(counter.volume(), 11 * l0 * l0);

    // Reordering the particles changes nothing: identity is the id.
    std::reverse(p.position.begin(), p.position.end());
    std::reverse(p.id.begin(), p.id.end());
    std::reverse(p.type.begin(), p.type.end());
    counter.update(p, 0.4, 0.1);
    EXPECT_EQ(counter.counted(), 11);
}

TEST(overtopping, restartKeepsTheHistory)
{
    functionObjects::overtopping first(vector(1.0, 0.3), +1, l0);
    particles p;
    p.append(vector(0.99, 0.35), particleType::fluid, 0, 0);
    p.append(vector(0.98, 0.35), particleType::fluid, 1, 0);
    first.update(p, 0.0, 0.0);
    p.position[0].x() = 1.01;
    first.update(p, 0.1, 0.1);
    ASSERT_EQ(first.counted(), 1);
    const std::string state = first.state();

    functionObjects::overtopping second(vector(1.0, 0.3), +1, l0);
    second.restoreState(dictionary::parse(state, "functionObjects"));
    EXPECT_EQ(second.counted(), 1);
    second.update(p, 0.1, 0.0);
    p.position[0].x() = 0.9; // back seaward, then over again: already counted
    second.update(p, 0.2, 0.1);
    p.position[0].x() = 1.02;
    p.position[1].x() = 1.02;
    second.update(p, 0.3, 0.1);
    EXPECT_EQ(second.counted(), 2);
}

TEST(overtopping, logFileHasHeaderAndRows)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsFunctionObjectsTest.log";
    std::filesystem::remove_all(dir);
    const auto controlDict = dictionary::parse("functions:\n  over: {type: overtopping, crest: [1.0, 0.3]}\n"
                                               "  gauges: {type: waveGauges, x: [0.5], writeControl: runTime,"
                                               " writeInterval: 0.1}\n",
                                               "controlDict");
    auto objects = functionObject::New(controlDict, {dir, "0", l0, 2.1 * l0});
    ASSERT_EQ(objects.size(), 2u);
    particles p = test::squareLattice(5, 5, l0);
    for (auto& x : p.position) x += vector(0.975, 0.31); // columns at x = 0.975 ... 1.015
    p.append(vector(0.995, 0.295), particleType::wall, 1000, 0); // the crest's wall, half a spacing under it
    for (int step = 0; step <= 4; ++step)
    {
        for (auto& f : objects) f->execute(p, 0.05 * step, step ? 0.05 : 0.0);
        for (auto& x : p.position) x.x() += 0.005;
    }
    std::ifstream in(dir / "postProcessing/over/0/overtopping.dat");
    ASSERT_TRUE(in);
    std::string line, last;
    int header = 0, rows = 0;
    while (std::getline(in, line))
    {
        (line[0] == '#' ? header : rows)++;
        last = line;
    }
    EXPECT_EQ(header, 2);
    EXPECT_EQ(rows, 5);
    // The columns moved 0.02 landward: those at 0.985 and 0.995 crossed, 10 particles.
    double t, rate, volume, count;
    std::istringstream(last) >> t >> rate >> volume >> count;
    EXPECT_EQ(count, 10);
    EXPECT_NEAR(volume, 10 * l0 * l0, 1e-15);
    EXPECT_TRUE(std::filesystem::exists(dir / "postProcessing/gauges/0/surfaceHeight.dat"));
}

// A 10 x 20 block on a bed at y = -l0/2: the gauge reads its top, wherever it stands between particles.
TEST(waveGauges, surfaceHeightIsTheWaterColumn)
{
    particles p = test::squareLattice(10, 20, l0);
    for (const double x : {0.03, 0.045, 0.05, 0.061})
        EXPECT_NEAR(functionObjects::waveGauges::surfaceHeight(p, x, l0), 0.195, 1e-12) << "x = " << x;
    // One particle a spacing above the surface raises it by a fraction of a spacing, not by l0.
    p.append(vector(0.05, 0.20), particleType::fluid, 1000, 0);
    EXPECT_NEAR(functionObjects::waveGauges::surfaceHeight(p, 0.05, l0), 0.195 + 0.5 * l0, 1e-12);
    EXPECT_TRUE(std::isnan(functionObjects::waveGauges::surfaceHeight(p, 0.5, l0)));
}

TEST(pressureProbes, interpolatesALinearField)
{
    particles p = test::squareLattice(20, 20, l0);
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = 5.0;
    EXPECT_NEAR(functionObjects::pressureProbes::sample(p, vector(0.1, 0.1), 2.1 * l0), 5.0, 1e-12);
    // Symmetric neighbourhood of a linear field: the mean is the value at the centre.
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = 1000.0 * (0.2 - p.position[i].y());
    EXPECT_NEAR(functionObjects::pressureProbes::sample(p, vector(0.105, 0.105), 2.1 * l0), 1000.0 * 0.095, 1e-9);
    EXPECT_TRUE(std::isnan(functionObjects::pressureProbes::sample(p, vector(5, 5), 2.1 * l0)));
}

// A sensor's face: the mean over a segment along the wall. On a field linear along the face the
// mean is the centre's value; on p = y^2 it is the centre's plus D^2/12, the segment's mean of
// (y - yc)^2, up to the interpolation's own error. A bad face is named.
TEST(pressureProbes, averagesOverTheSensorFace)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsFunctionObjectsTest.sensor";
    std::filesystem::remove_all(dir);
    const auto controlDict = dictionary::parse("functions:\n"
                                               "  point: {type: pressureProbes, points: [[0.105, 0.105]]}\n"
                                               "  face: {type: pressureProbes, points: [[0.105, 0.105]],\n"
                                               "         sensor: {diameter: 0.08, tangent: [0, 2]}}\n",
                                               "system/controlDict");
    auto objects = functionObject::New(controlDict, {dir, "0", l0, 2.1 * l0});
    ASSERT_EQ(objects.size(), 2u);
    particles p = test::squareLattice(21, 21, l0);
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = 1000.0 * (0.2 - p.position[i].y());
    for (auto& f : objects) f->execute(p, 0.0, 0.0);
    EXPECT_NEAR(lastRow(dir / "postProcessing/point/0/p.dat")[1], 95.0, 1e-9);
    EXPECT_NEAR(lastRow(dir / "postProcessing/face/0/p.dat")[1], 95.0, 1e-9);
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = 1e6 * std::pow(p.position[i].y() - 0.105, 2);
    for (auto& f : objects) f->execute(p, 0.1, 0.1);
    const double point = lastRow(dir / "postProcessing/point/0/p.dat")[1];
    const double face = lastRow(dir / "postProcessing/face/0/p.dat")[1];
    EXPECT_NEAR(face - point, 1e6 * 0.08 * 0.08 / 12.0, 0.05 * 1e6 * 0.08 * 0.08 / 12.0);

    const std::string bad = test::inputErrorOf(
        [&]
        {
            functionObject::New(dictionary::parse("functions:\n  f: {type: pressureProbes, points: [[0, 0]],\n"
                                                  "      sensor: {diameter: 0, tangent: [0, 1]}}\n",
                                                  "system/controlDict"),
                                {dir, "0", l0, 2.1 * l0});
        });
    EXPECT_NE(bad.find("system/controlDict:3:"), std::string::npos) << bad;
    EXPECT_NE(bad.find("diameter"), std::string::npos) << bad;
}

// Interior particles 1 % compressed, surface particles far below n0 (geometry, not compression):
// the error is 1 % everywhere it is judged, and the volume N l0^2 n0 / <n*> is 1/1.01 of the start.
// One particle fewer than at the start shows as 1/N less water.
TEST(incompressibility, errorAndVolumeOverInteriorFluid)
{
    const double n0 = 6.54;
    particles p = test::squareLattice(6, 6, l0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const bool edge = i % 6 == 0 || i % 6 == 5 || i / 6 == 0 || i / 6 == 5;
        p.freeSurface[i] = edge;
        p.numberDensity[i] = edge ? 0.6 * n0 : (i % 2 ? 1.01 : 0.99) * n0;
    }
    const auto f = functionObjects::incompressibility::measure(p, n0, 36);
    EXPECT_EQ(f.interior, 16u);
    EXPECT_NEAR(f.meanError, 0.01, 1e-12);
    EXPECT_NEAR(f.maxError, 0.01, 1e-12);
    EXPECT_NEAR(f.volumeChange, 0.0, 1e-12) << "the mean of 0.99 and 1.01 n0 is n0";
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.freeSurface[i]) p.numberDensity[i] = 1.01 * n0;
    EXPECT_NEAR(functionObjects::incompressibility::measure(p, n0, 36).volumeChange, 1.0 / 1.01 - 1.0, 1e-12);
    EXPECT_NEAR(functionObjects::incompressibility::measure(p, n0, 37).volumeChange, 36.0 / 37.0 / 1.01 - 1.0, 1e-12);
    p.type[7] = particleType::wall; // walls are not water
    EXPECT_EQ(functionObjects::incompressibility::measure(p, n0, 36).interior, 15u);
}

// The log: a NaN row for the starting state (no n* yet), then one row per step; the start count
// survives a restart.
TEST(incompressibility, logAndRestart)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsIncompressibilityTest";
    std::filesystem::remove_all(dir);
    const auto controlDict =
        dictionary::parse("functions:\n  incompressibility: {type: incompressibility}\n", "controlDict");
    auto objects = functionObject::New(controlDict, {dir, "0", l0, 2.1 * l0, 6.54});
    ASSERT_EQ(objects.size(), 1u);
    particles p = test::squareLattice(4, 4, l0);
    for (auto& n : p.numberDensity) n = 6.54 * 1.02;
    for (int step = 0; step <= 2; ++step) objects[0]->execute(p, 0.1 * step, step ? 0.1 : 0.0);
    EXPECT_EQ(objects[0]->state(), "startFluidParticles: 16");
    std::ifstream in(dir / "postProcessing/incompressibility/0/incompressibility.dat");
    std::string line;
    std::vector<std::string> rows;
    while (std::getline(in, line))
        if (line[0] != '#') rows.push_back(line);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NE(rows[0].find("nan"), std::string::npos) << rows[0];
    double t, mean, max, interior, volume;
    std::istringstream(rows[2]) >> t >> mean >> max >> interior >> volume;
    EXPECT_NEAR(mean, 0.02, 1e-9);
    EXPECT_EQ(interior, 16);
    EXPECT_NEAR(volume, 1.0 / 1.02 - 1.0, 1e-9);

    auto restarted = functionObject::New(controlDict, {dir, "0.2", l0, 2.1 * l0, 6.54});
    restarted[0]->restoreState(dictionary::parse("startFluidParticles: 20\n", "state"));
    EXPECT_EQ(restarted[0]->state(), "startFluidParticles: 20");
}

// Energy of a known state: 16 particles of m = rho l0^2 at rest on a lattice from y = 0 (lattice
// rows at 0, l0, 2 l0, 3 l0), then all moving at 2 m/s; walls carry none.
TEST(energy, kineticAndPotentialOfFluidParticles)
{
    const double rho = 1000.0, m = rho * l0 * l0;
    const vector g(0.0, -9.81);
    particles p = test::squareLattice(4, 4, l0);
    double heights = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) heights += p.position[i].y();
    auto f = functionObjects::energy::measure(p, m, g);
    EXPECT_DOUBLE_EQ(f.kinetic, 0.0);
    EXPECT_NEAR(f.potential, m * 9.81 * heights, 1e-12);
    for (auto& u : p.velocity) u = vector(1.2, -1.6);
    p.type[0] = particleType::wall;
    f = functionObjects::energy::measure(p, m, g);
    EXPECT_NEAR(f.kinetic, 15 * 0.5 * m * 4.0, 1e-12);
    EXPECT_NEAR(f.potential, m * 9.81 * (heights - p.position[0].y()), 1e-12);
}

// The change column is against the state the history began with, also after a restart.
TEST(energy, changeSinceTheStartSurvivesARestart)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsEnergyTest";
    std::filesystem::remove_all(dir);
    const auto controlDict = dictionary::parse("functions:\n  energy: {type: energy}\n", "controlDict");
    const functionObjectContext context{dir, "0", l0, 2.1 * l0, 6.54, 1000.0, vector(0.0, -9.81)};
    auto objects = functionObject::New(controlDict, context);
    ASSERT_EQ(objects.size(), 1u);
    particles p = test::squareLattice(4, 4, l0);
    objects[0]->execute(p, 0.0, 0.0);
    for (auto& x : p.position) x.y() -= 0.5; // every particle falls 0.5 m, at rest again
    objects[0]->execute(p, 0.1, 0.1);
    const double m = 1000.0 * l0 * l0, drop = -16 * m * 9.81 * 0.5;
    auto row = lastRow(dir / "postProcessing/energy/0/energy.dat"); // time, kinetic, potential, total, change
    ASSERT_EQ(row.size(), 5u);
    EXPECT_NEAR(row[4], drop, 1e-9);
    EXPECT_NEAR(row[3], row[1] + row[2], 1e-12);

    auto restarted = functionObject::New(controlDict, {dir, "0.1", l0, 2.1 * l0, 6.54, 1000.0, vector(0.0, -9.81)});
    restarted[0]->restoreState(dictionary::parse(objects[0]->state() + "\n", "state"));
    restarted[0]->execute(p, 0.1, 0.0);
    row = lastRow(dir / "postProcessing/energy/0.1/energy.dat");
    ASSERT_EQ(row.size(), 5u);
    EXPECT_NEAR(row[4], drop, 1e-9) << "the restart must measure from the first run's start";
    std::filesystem::remove_all(dir);
}

// The split by class: a step in which a free-surface particle rises 0.1 m and a particle below the
// surface starts moving at 2 m/s puts each change in its column; the particles are reordered between
// the steps (ids follow them), and the split goes on from where it was after a restart.
TEST(energy, changeByClassFollowsEachParticlesFlag)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsEnergyByClassTest";
    std::filesystem::remove_all(dir);
    const auto controlDict = dictionary::parse("functions:\n  energy: {type: energy, byClass: true}\n", "controlDict");
    const functionObjectContext context{dir, "0", l0, 2.1 * l0, 6.54, 1000.0, vector(0.0, -9.81)};
    auto objects = functionObject::New(controlDict, context);
    particles p;
    p.append(vector(0.0, 0.2), particleType::fluid, 7, 0);
    p.append(vector(0.5, 0.1), particleType::fluid, 3, 0);
    p.append(vector(0.2, 0.0), particleType::wall, 9, 0);
    objects[0]->execute(p, 0.0, 0.0);
    p.permute({1, 2, 0}); // particle 3 first, then the wall, then 7
    p.freeSurface = {0, 1, 1};
    p.position[2].y() += 0.1;         // the surface particle 7 rises
    p.velocity[0] = vector(0.0, 2.0); // particle 3, below the surface, speeds up
    p.velocity[1] = vector(5.0, 0.0); // walls have no energy
    objects[0]->execute(p, 0.1, 0.1);
    const double m = 1000.0 * l0 * l0;
    auto row = lastRow(dir / "postProcessing/energy/0/energy.dat");
    ASSERT_EQ(row.size(), 7u);
    EXPECT_NEAR(row[5], m * 9.81 * 0.1, 1e-12) << "the surface particle's rise";
    EXPECT_NEAR(row[6], 0.5 * m * 4.0, 1e-12) << "the kinetic energy below the surface";
    EXPECT_NEAR(row[5] + row[6], row[4], 1e-9) << "the two columns add up to the change";

    auto restarted = functionObject::New(controlDict, {dir, "0.1", l0, 2.1 * l0, 6.54, 1000.0, vector(0.0, -9.81)});
    restarted[0]->restoreState(dictionary::parse(objects[0]->state() + "\n", "state"));
    restarted[0]->execute(p, 0.1, 0.0); // the starting state of the restart: nothing changes
    p.velocity[2] = vector(1.0, 0.0);   // the surface particle moves off
    restarted[0]->execute(p, 0.2, 0.1);
    row = lastRow(dir / "postProcessing/energy/0.1/energy.dat");
    ASSERT_EQ(row.size(), 7u);
    EXPECT_NEAR(row[5], m * 9.81 * 0.1 + 0.5 * m, 1e-12);
    EXPECT_NEAR(row[6], 0.5 * m * 4.0, 1e-12);
    std::filesystem::remove_all(dir);
}

namespace
{
//- Water 10 rows deep against a vertical wall region "wall" (three columns at x >= 0.2), with a
//  sheet two particles thick up the wall to y = 0.25 and a drop on the wall at y = 0.35 that has
//  come off it; the other wall region "bed" under it all
particles wallWithRunUp()
{
    particles p;
    p.regionNames = {"water", "bed", "wall"};
    std::int64_t id = 0;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 10; ++j) p.append(vector(i * l0, j * l0), particleType::fluid, id++, 0);
    for (int j = 10; j <= 25; ++j)
        for (int i = 18; i < 20; ++i) p.append(vector(i * l0, j * l0), particleType::fluid, id++, 0);
    p.append(vector(0.19, 0.35), particleType::fluid, id++, 0);
    for (int i = -3; i < 23; ++i)
        for (int j = -3; j < 0; ++j) p.append(vector(i * l0, j * l0), particleType::wall, id++, 1);
    for (int i = 20; i < 23; ++i)
        for (int j = 0; j < 50; ++j) p.append(vector(i * l0, j * l0), particleType::wall, id++, 2);
    p.freeSurface.assign(p.size(), 0);
    return p;
}
} // namespace

TEST(runUp, isTheTopOfTheWaterConnectedToTheBodyOnTheWall)
{
    const particles p = wallWithRunUp();
    // The drop at 0.35 is on the wall but not connected; the sheet's top particle is at 0.25
    const functionObjects::runUp::point r = functionObjects::runUp::measure(p, 2, l0, 1.5 * l0, 1.5 * l0);
    EXPECT_NEAR(r.y, 0.25 + 0.5 * l0, 1e-12);
    EXPECT_NEAR(r.x, 0.19, 1e-12);
    // On the bed region the highest water touching it is the bottom row
    EXPECT_NEAR(functionObjects::runUp::measure(p, 1, l0, 1.5 * l0, 1.5 * l0).y, 0.5 * l0, 1e-12);
    // Joined to the sheet (a gap of 11 spacings), the drop is run-up
    EXPECT_NEAR(functionObjects::runUp::measure(p, 2, l0, 1.5 * l0, 11 * l0).y, 0.35 + 0.5 * l0, 1e-12);
}

TEST(runUp, logsAndSummarisesAndNamesABadRegion)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsFunctionObjectsTest.runUp";
    std::filesystem::remove_all(dir);
    const auto controlDict = dictionary::parse("functions:\n  runUp: {type: runUp, wall: wall}\n"
                                               "  bad: {type: runUp, wall: paddle}\n",
                                               "system/controlDict");
    auto objects = functionObject::New(controlDict, {dir, "0", l0, 2.1 * l0});
    ASSERT_EQ(objects.size(), 2u);
    particles p = wallWithRunUp();
    objects[0]->execute(p, 0.0, 0.0);
    const std::vector<double> row = lastRow(dir / "postProcessing/runUp/0/runUp.dat");
    ASSERT_EQ(row.size(), 3u);
    EXPECT_NEAR(row[1], 0.255, 1e-12);
    EXPECT_NE(objects[0]->summary().find("highest 0.255 m at t = 0 s"), std::string::npos) << objects[0]->summary();
    const std::string bad = test::inputErrorOf([&] { objects[1]->execute(p, 0.0, 0.0); });
    EXPECT_NE(bad.find("system/controlDict:3:28:"), std::string::npos) << bad;
    EXPECT_NE(bad.find("'paddle' is not a wall region"), std::string::npos) << bad;
    EXPECT_NE(bad.find("water bed wall"), std::string::npos) << bad;
    const std::string distance = test::inputErrorOf(
        [&]
        {
            functionObject::New(dictionary::parse("functions:\n  r: {type: runUp, wall: wall, gap: 0}\n", "c"),
                                {dir, "0", l0, 2.1 * l0});
        });
    EXPECT_NE(distance.find("expected a length"), std::string::npos) << distance;
}

namespace
{
const char* const tankDict = "particleSpacing: 0.01\n"
                             "fluid:\n  - {name: water, type: box, min: [0, 0], max: [0.5, 0.25]}\n"
                             "walls:\n  - {name: tank, type: polyline, solid: right,"
                             " points: [[0, 0.35], [0, 0], [0.5, 0], [0.5, 0.35]]}\n";

//- The particles mpsParticleGen makes of a particleDict, every particle at the hydrostatic pressure
//  of still water up to y = h (rho = 1000, g = 9.81), none below zero
particles hydrostaticParticles(const std::string& name, const std::string& particleDict, double h)
{
    const auto dir = std::filesystem::temp_directory_path() / ("mpsForcesTest." + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system/particleDict") << particleDict;
    particleFileInfo info;
    particles p = particleGenerator(dir).generate(info);
    for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = std::max(0.0, 1000.0 * 9.81 * (h - p.position[i].y()));
    return p;
}
} // namespace

// The tank of tutorials/hydrostatic (still water h = 0.25 m, every particle at its hydrostatic
// pressure): on its right wall (a box around it) the face particles' pressure integrated is
// rho g h^2 / 2 to 0.2 %: along the wall the midpoint rule of a linear pressure is exact, and only the
// particle at the corner with the bed, whose normal leans 13 degrees, is off (it also gives the wall
// a vertical force of 1.8 % of the horizontal). The moment about the wall's foot is -rho g h^3 / 6;
// the bed's face carries the weight of the water over it.
TEST(forces, tankWallAndBedCarryTheHydrostaticLoad)
{
    const double h = 0.25;
    const particles p = hydrostaticParticles("tank", tankDict, h);
    const int tank = p.regionIndex("tank");
    const double exact = 1000.0 * 9.81 * h * h / 2.0;
    const auto wall = functionObjects::forces::faces(p, tank, l0, vector(0.45, 0.0), vector(1.0, 1.0));
    EXPECT_EQ(wall.size(), 37u); // the face column, y = 0.005 to 0.345, and the top of the wall
    const auto f = functionObjects::forces::integrate(p, wall, l0, vector(0.5, 0.0));
    EXPECT_NEAR(f.Fx, exact, 0.003 * exact);
    EXPECT_NEAR(f.Fy, 0.0, 0.02 * exact);
    const double moment = -1000.0 * 9.81 * h * h * h / 6.0;
    EXPECT_NEAR(f.M, moment, 0.01 * std::abs(moment));
    // The bed away from the corners: its face row at y = -0.005, n = +y exactly
    const auto bed = functionObjects::forces::faces(p, tank, l0, vector(0.05, -1.0), vector(0.45, 0.0));
    EXPECT_EQ(bed.size(), 40u);
    const auto b = functionObjects::forces::integrate(p, bed, l0, vector::Zero());
    EXPECT_NEAR(b.Fy, -1000.0 * 9.81 * (h + 0.005) * 0.4, 1e-9 * exact);
    EXPECT_NEAR(b.Fx, 0.0, 1e-9 * exact);
}

// Logged with its header, summarised with its largest values; a region that is not a wall, or a
// box with no face in it, is an error at 'wall'.
TEST(forces, logsSummarisesAndNamesABadRegion)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsFunctionObjectsTest.forces";
    std::filesystem::remove_all(dir);
    const auto controlDict = dictionary::parse(
        "functions:\n  wallForce: {type: forces, wall: tank, box: {min: [0.45, 0], max: [1, 1]}}\n"
        "  bad: {type: forces, wall: water}\n"
        "  empty: {type: forces, wall: tank, box: {min: [5, 5], max: [6, 6]}}\n",
        "system/controlDict");
    auto objects = functionObject::New(controlDict, {dir, "0", l0, 2.1 * l0});
    ASSERT_EQ(objects.size(), 3u);
    particles p = hydrostaticParticles("log", tankDict, 0.25);
    objects[0]->execute(p, 0.0, 0.0);
    const std::vector<double> row = lastRow(dir / "postProcessing/wallForce/0/forces.dat");
    ASSERT_EQ(row.size(), 4u);
    const auto faces = functionObjects::forces::faces(p, p.regionIndex("tank"), l0, vector(0.45, 0), vector(1, 1));
    const auto f = functionObjects::forces::integrate(p, faces, l0, vector::Zero());
    EXPECT_NEAR(row[1], f.Fx, 1e-4);
    EXPECT_NEAR(row[3], f.M, 1e-4);
    EXPECT_NE(objects[0]->summary().find("largest Fx 305.95"), std::string::npos) << objects[0]->summary();
    const std::string bad = test::inputErrorOf([&] { objects[1]->execute(p, 0.0, 0.0); });
    EXPECT_NE(bad.find("system/controlDict:3:"), std::string::npos) << bad;
    EXPECT_NE(bad.find("'water' is not a wall region"), std::string::npos) << bad;
    const std::string empty = test::inputErrorOf([&] { objects[2]->execute(p, 0.0, 0.0); });
    EXPECT_NE(empty.find("has no face particle in the box"), std::string::npos) << empty;
}
