// Irregular seas of a piston or flap (constant/waveProperties, waves.type irregular): the paddle
// signal of a JONSWAP sea, through the transfer function, holds the target Hm0 and Tp; the same
// seed gives the same sea bit for bit; the ramps; a spectrum file; the entries are checked.
#include "boundary/waveMaker/irregularSea/irregularSea.H"
#include "boundary/waveMaker/waveMaker/waveMaker.H"
#include "boundary/waveMaker/waveTheory/waveTheory.H"
#include "inputErrorOf.H"
#include "io/dictionary.H"

#include <gtest/gtest.h>
#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

using namespace mps;

namespace
{

constexpr double g = 9.81, depth = 0.2;

//- The `waves` dictionary of these entries (type irregular unless they say)
irregularSea seaOf(const std::string& entries, const std::filesystem::path& caseDir = ".")
{
    const std::string text = entries.find("type:") == std::string::npos ? entries + "type: irregular\n" : entries;
    return irregularSea::read(dictionary::parse(text, "constant/waveProperties"), depth, g, waveTheory::pistonTransfer,
                              caseDir);
}

struct measuredSea
{
    double significantHeight, peakFrequency;
};

//- Hm0 and the peak frequency of the surface a paddle signal makes by linear theory: X(t)
//  sampled over one repetition of the sea, each FFT bin up to 10 Hz (the seas here end at 3 Hz)
//  times the piston's H/S at its k
measuredSea measure(const paddleSignal& signal, double df)
{
    const int samples = 8192;
    const double record = 1.0 / df, dt = record / samples;
    std::vector<double> x(samples);
    for (int i = 0; i < samples; ++i) x[i] = signal.value(100.0 * record + i * dt); // past the ramp
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, x);
    double m0 = 0.0, largest = 0.0, peak = 0.0;
    for (int n = 1; n < samples / 2 && n * df < 10.0; ++n)
    {
        const double f = n * df;
        const double transfer = waveTheory::pistonTransfer(waveTheory::waveNumber(1.0 / f, depth, g) * depth);
        const double a = 2.0 * std::abs(spectrum[n]) / samples * transfer; // the surface's amplitude
        m0 += 0.5 * a * a;
        if (a > largest) largest = a, peak = f;
    }
    return {4.0 * std::sqrt(m0), peak};
}

const std::string jonswap = "spectrum: JONSWAP\nsignificantWaveHeight: 0.05\npeakPeriod: 1.2\n"
                            "components: 200\nseed: 42\nrampTime: 3\n";

} // namespace

TEST(irregularSea, jonswapPaddleSignalHoldsTheTargetHm0AndTp)
{
    const irregularSea sea = seaOf(jonswap);
    ASSERT_EQ(sea.frequency.size(), 200u);
    EXPECT_NEAR(sea.frequency.front(), 0.5 / 1.2, sea.df);
    EXPECT_NEAR(sea.frequency.back(), 3.0 / 1.2, sea.df);
    const auto signal = sea.signal();
    const measuredSea measured = measure(*signal, sea.df);
    EXPECT_NEAR(measured.significantHeight, 0.05, 0.03 * 0.05);
    EXPECT_NEAR(measured.peakFrequency, 1.0 / 1.2, sea.df);
    // Pierson-Moskowitz: the same Hm0, a broader peak (gamma 1)
    const irregularSea pm = seaOf("spectrum: PiersonMoskowitz\nsignificantWaveHeight: 0.05\npeakPeriod: 1.2\n");
    EXPECT_NEAR(measure(*pm.signal(), pm.df).significantHeight, 0.05, 0.03 * 0.05);
    EXPECT_LT(*std::max_element(pm.density.begin(), pm.density.end()),
              *std::max_element(sea.density.begin(), sea.density.end()) / 1.5);
}

TEST(irregularSea, sameSeedSameSeaBitForBit)
{
    const auto a = seaOf(jonswap).signal(), b = seaOf(jonswap).signal();
    std::string other = jonswap;
    other.replace(other.find("seed: 42"), 8, "seed: 43");
    const auto c = seaOf(other).signal();
    int differ = 0;
    for (double t = 0.0; t < 60.0; t += 0.013)
    {
        EXPECT_EQ(a->value(t), b->value(t));
        EXPECT_EQ(a->rate(t), b->rate(t));
        differ += a->value(t) != c->value(t);
    }
    EXPECT_GT(differ, 4000);
    // The phases lie in [0, 2 pi)
    const irregularSea sea = seaOf(jonswap);
    for (const double phase : sea.phase)
    {
        EXPECT_GE(phase, 0.0);
        EXPECT_LT(phase, 2.0 * M_PI);
    }
    EXPECT_NE(sea.phase[0], sea.phase[1]);
}

TEST(irregularSea, rampsInAndOutWithAConsistentRate)
{
    const irregularSea sea = seaOf(jonswap + "duration: 20\n");
    const auto signal = sea.signal();
    EXPECT_EQ(signal->value(0.0), 0.0);
    EXPECT_EQ(signal->value(20.0), 0.0);
    EXPECT_EQ(signal->value(25.0), 0.0);
    EXPECT_EQ(signal->rate(25.0), 0.0);
    // The rate is the derivative of the value, in the ramps and between them
    for (const double t : {0.7, 2.9, 9.0, 17.5, 19.8})
    {
        const double h = 1e-6;
        const double difference = (signal->value(t + h) - signal->value(t - h)) / (2.0 * h);
        EXPECT_NEAR(signal->rate(t), difference, 1e-7 * (1.0 + std::abs(difference))) << "t = " << t;
    }
}

TEST(irregularSea, spectrumFromAFile)
{
    const auto dir = std::filesystem::temp_directory_path() / "mpsIrregularSeaTest";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "constant");
    {
        // The JONSWAP sea above, tabulated every 0.01 Hz
        const irregularSea target = seaOf(jonswap);
        const double scale = target.density[0] / jonswapShape(target.frequency[0], 1.0 / 1.2, 3.3);
        std::ofstream f(dir / "constant/spectrum.dat");
        f << "# f [Hz]  S [m^2/Hz]\n";
        for (int n = 30; n <= 300; ++n) f << 0.01 * n << " " << scale * jonswapShape(0.01 * n, 1.0 / 1.2, 3.3) << "\n";
    }
    const irregularSea sea = seaOf("spectrum: file\nfile: constant/spectrum.dat\ncomponents: 300\n", dir);
    EXPECT_NEAR(sea.significantHeight, 0.05, 0.02 * 0.05);
    EXPECT_NEAR(1.0 / sea.peakPeriod, 1.0 / 1.2, 0.01);
    EXPECT_NEAR(measure(*sea.signal(), sea.df).significantHeight, sea.significantHeight, 1e-3 * 0.05);

    {
        std::ofstream f(dir / "constant/bad.dat");
        f << "0.5 0.001\n0.6 x\n";
    }
    const std::string bad = test::inputErrorOf([&] { seaOf("spectrum: file\nfile: constant/bad.dat\n", dir); });
    EXPECT_NE(bad.find("bad.dat:2: expected two numbers `f S`"), std::string::npos) << bad;
}

TEST(irregularSea, replaysASurfaceRecord)
{
    // A record of three waves on the bins of its length (N = 1000, dt = 0.02 s: df = 0.05 Hz),
    // starting at t0 = 5 s on a level of 0.2 m; one component (3.5 Hz) lies outside the band
    const auto dir = std::filesystem::temp_directory_path() / "mpsIrregularSeaTest.record";
    std::filesystem::create_directories(dir / "constant");
    const double f[] = {0.8, 1.1, 1.45, 3.5}, a[] = {0.01, 0.006, 0.003, 0.002}, phase[] = {0.3, 2.0, -1.2, 0.7};
    auto record = [&](double t, bool all)
    {
        double eta = 0.0;
        for (int n = 0; n < (all ? 4 : 3); ++n) eta += a[n] * std::cos(2 * M_PI * f[n] * t + phase[n]);
        return eta;
    };
    {
        std::ofstream out(dir / "constant/surface.dat");
        out.precision(17);
        out << "# t [s]  eta [m]\n";
        for (int i = 0; i < 1000; ++i) out << 5.0 + 0.02 * i << " " << 0.2 + record(5.0 + 0.02 * i, true) << "\n";
    }
    const irregularSea sea =
        seaOf("type: surfaceFile\nfile: constant/surface.dat\nfrequencyBand: [0.1, 3]\nrampTime: 0\n", dir);
    // Every bin of the band is a component; the three waves are where they were put
    EXPECT_EQ(sea.frequency.size(), 59u); // 0.1 to 3 Hz every 0.05 Hz, both ends
    EXPECT_NEAR(sea.significantHeight, 4.0 * std::sqrt(0.5 * (1e-4 + 3.6e-5 + 9e-6)), 1e-12);
    EXPECT_NEAR(sea.peakPeriod, 1.0 / 0.8, 1e-12);
    // By linear theory the surface at the paddle, sum a cos(omega t + phase + pi/2), is the record
    // without the component outside the band, on the record's times and after them (it repeats)
    for (const double t : {5.0, 7.33, 19.98, 25.0 + 3.17})
    {
        double eta = 0.0;
        for (std::size_t n = 0; n < sea.frequency.size(); ++n)
            eta += sea.amplitude[n] * std::cos(2 * M_PI * sea.frequency[n] * t + sea.phase[n] + 0.5 * M_PI);
        EXPECT_NEAR(eta, record(t, false), 1e-12) << "t = " << t;
    }
    // ... and the paddle moves by each component's stroke
    const auto signal = sea.signal();
    double x = 0.0;
    for (std::size_t n = 0; n < sea.frequency.size(); ++n)
        x += sea.amplitude[n] / sea.transfer[n] * std::cos(2 * M_PI * sea.frequency[n] * 9.1 + sea.phase[n]);
    EXPECT_NEAR(signal->value(9.1), x, 1e-14);

    {
        std::ofstream out(dir / "constant/uneven.dat");
        out << "0 0\n0.02 0.001\n0.04 0.002\n0.07 0.001\n0.08 0\n0.1 0\n0.12 0\n0.14 0\n0.16 0\n";
    }
    const std::string uneven =
        test::inputErrorOf([&] { seaOf("type: surfaceFile\nfile: constant/uneven.dat\n", dir); });
    EXPECT_NE(uneven.find("uneven.dat: row 4: the record is not evenly sampled"), std::string::npos) << uneven;
}

TEST(irregularSea, checksItsEntries)
{
    auto errorOf = [](const std::string& entries) { return test::inputErrorOf([&] { seaOf(entries); }); };
    EXPECT_NE(errorOf("spectrum: Bretschneider\n").find("constant/waveProperties:1:"), std::string::npos);
    EXPECT_NE(errorOf("peakPeriod: 1\n").find("significantWaveHeight"), std::string::npos);
    const std::string band = errorOf("significantWaveHeight: 0.05\npeakPeriod: 1\nfrequencyBand: [2, 1]\n");
    EXPECT_NE(band.find("constant/waveProperties:3:"), std::string::npos) << band;
    EXPECT_NE(band.find("fmin < fmax"), std::string::npos) << band;
    const std::string gamma = errorOf("significantWaveHeight: 0.05\npeakPeriod: 1\npeakEnhancement: 0.5\n");
    EXPECT_NE(gamma.find("gamma >= 1"), std::string::npos) << gamma;
    const std::string duration = errorOf("significantWaveHeight: 0.05\npeakPeriod: 1\nrampTime: 2\nduration: 3\n");
    EXPECT_NE(duration.find("twice rampTime"), std::string::npos) << duration;
}

TEST(irregularSea, aPistonMakesTheSeaOfItsWavesEntry)
{
    // The wave maker reads `waves`: the piston's signal is the sea's, and an entry of regular waves
    // beside it is unknown (no absorption, which would measure the water; the water in front of the
    // paddle is as deep as waterDepth says, which the wave maker checks)
    particles p;
    p.regionNames = {"paddle", "water"};
    p.append(vector(0.0, 0.05), particleType::wall, 0, 0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 20; ++j)
            p.append(vector(0.005 + 0.01 * i, 0.005 + 0.01 * j), particleType::fluid, 1 + 20 * i + j, 1);
    const auto d = dictionary::parse("waveMaker:\n  type: piston\n  paddle: paddle\n  waterDepth: 0.2\n"
                                     "  activeAbsorption: false\n"
                                     "  waves: {type: irregular, significantWaveHeight: 0.05, peakPeriod: 1.2,\n"
                                     "          components: 200, seed: 42, rampTime: 3}\n",
                                     "constant/waveProperties");
    const auto maker = waveMaker::New(d, {".", p, 0.0, g, 0.01, "0"});
    const auto sea = seaOf(jonswap);
    EXPECT_EQ(maker->signal().value(7.3), sea.signal()->value(7.3));
    ASSERT_TRUE(maker->sea());
    EXPECT_EQ(maker->sea()->amplitude, sea.amplitude);
    // Its components as the table mpsWaveAnalysis reads: one row each, `f S ...`
    const auto table = std::filesystem::temp_directory_path() / "mpsIrregularSeaTest.components/targetSpectrum.dat";
    maker->sea()->writeComponents(table);
    std::ifstream in(table);
    int rows = 0;
    double f = 0.0, S = 0.0;
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream(line) >> f >> S;
        EXPECT_EQ(f, sea.frequency[rows]) << line;
        ++rows;
    }
    EXPECT_EQ(rows, 200);
    EXPECT_NE(maker->description().find("irregular waves, JONSWAP (gamma 3.3), Hm0 = 0.05 m"), std::string::npos)
        << maker->description();
    const std::string both = test::inputErrorOf(
        [&]
        {
            waveMaker::New(dictionary::parse("waveMaker: {type: piston, paddle: paddle, waterDepth: 0.2, "
                                             "waveHeight: 0.04, waves: {type: irregular, "
                                             "significantWaveHeight: 0.05, peakPeriod: 1}}\n",
                                             "constant/waveProperties"),
                           {".", p, 0.0, g, 0.01, "0"});
        });
    EXPECT_NE(both.find("waveHeight"), std::string::npos) << both;

    // A restart from the displaced paddle (a new maker from the particles at t = 7.3 s) continues
    // the same motion: the sea is a function of time alone
    particles displaced = p;
    maker->move(displaced, 7.3);
    const auto restarted = waveMaker::New(d, {".", displaced, 7.3, g, 0.01, "0"});
    particles again = displaced;
    restarted->move(again, 11.9);
    maker->move(displaced, 11.9);
    EXPECT_NEAR((again.position[0] - displaced.position[0]).norm(), 0.0, 1e-15);
    EXPECT_EQ(again.velocity[0], displaced.velocity[0]);

    // A flap makes the same sea through its own transfer function, tan theta = X / h
    const auto flap = waveMaker::New(
        dictionary::parse("waveMaker:\n  type: flap\n  paddle: paddle\n  waterDepth: 0.2\n  hinge: [0, 0]\n"
                          "  waves: {type: irregular, significantWaveHeight: 0.05, peakPeriod: 1.2,\n"
                          "          components: 200, seed: 42, rampTime: 3}\n",
                          "constant/waveProperties"),
        {".", p, 0.0, g, 0.01, "0"});
    ASSERT_TRUE(flap->sea());
    EXPECT_EQ(flap->sea()->phase, sea.phase);
    EXPECT_EQ(flap->sea()->transfer[7], waveTheory::flapTransfer(sea.waveNumber[7] * depth));
    double x = 0.0;
    for (std::size_t n = 0; n < sea.frequency.size(); ++n)
        x += sea.amplitude[n] / flap->sea()->transfer[n] * std::cos(2 * M_PI * sea.frequency[n] * 7.3 + sea.phase[n]);
    EXPECT_NEAR(flap->signal().value(7.3), x, 1e-14);
    const vector moved = flap->position(vector(0.0, 0.2), 7.3); // the paddle at the still-water level
    EXPECT_NEAR(moved.x(), 0.2 * std::sin(std::atan(x / 0.2)), 1e-14);
}
