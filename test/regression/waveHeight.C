// Regular waves at a gauge against their target: wave height and period, three ways.
//
//     waveHeight CASE GAUGE_X START END H T [maxHeightError=0.10] [maxPeriodError=0.02] [MEASURE]
//
// Reads postProcessing/<name>/0/surfaceHeight.dat of the first waveGauges function object that has
// a gauge at x = GAUGE_X, over [START, END] s, and prints every measure; MEASURE says which one is
// asserted:
// - zeroUpCrossing (the default): the mean level is subtracted; a wave runs from one up-crossing to
//   the next, with a hysteresis of H/10 so that particle-scale jitter makes no crossings. Its height
//   is its crest minus its trough; the period is the mean spacing of the up-crossings. The height
//   holds the wave's harmonics too (a third harmonic adds to it in full).
// - firstHarmonic: a least-squares fit of c + sum_n a_n cos(n w t) + b_n sin(n w t), n = 1..3, with
//   w the one that fits best (the period); the height is H1 = 2 |(a_1, b_1)|, what linear
//   wave-maker theory predicts (doc/waves.md).
// - incidentWave: the same fit at every gauge of the file within half a wavelength of GAUGE_X (the
//   linear wavelength at T and the gauges' mean depth), with the one period that fits them all
//   best; then their first harmonics Z(x) (eta = Re Z e^{iwt}) are fitted by a linear wave going
//   each way, A_I e^{-ikx} + A_R e^{ikx}, k from the dispersion relation at that period (the
//   least-squares method of Mansard & Funke 1980). The height is the incident wave's, 2 |A_I|: a
//   wave reflected from the far end, which makes a gauge's H1 rise and fall along the flume, and
//   the particle-scale noise of one gauge leave it.
// Exits 1 when the height is off H by more than maxHeightError, or the period off T by more than
// maxPeriodError.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
constexpr int harmonics = 3;

// The mean and the first three harmonics of the period fitted to each record (the columns of
// records, all sampled at t)
struct harmonicFit
{
    Eigen::MatrixXd coefficients; // (1 + 2 harmonics) x records: c, a_1, b_1, a_2, ...
    double residualRms;           // over all records
    // eta = Re(Z e^{iwt}) for the first harmonic of record r
    std::complex<double> firstHarmonic(Eigen::Index r) const { return {coefficients(1, r), -coefficients(2, r)}; }
    double firstHarmonicHeight(Eigen::Index r = 0) const { return 2.0 * std::abs(firstHarmonic(r)); }
};

harmonicFit fitHarmonics(const std::vector<double>& t, const Eigen::MatrixXd& records, double period)
{
    const double w = 2.0 * M_PI / period;
    Eigen::MatrixXd A(t.size(), 1 + 2 * harmonics);
    for (std::size_t k = 0; k < t.size(); ++k)
    {
        A(k, 0) = 1.0;
        for (int n = 1; n <= harmonics; ++n)
        {
            A(k, 2 * n - 1) = std::cos(n * w * t[k]);
            A(k, 2 * n) = std::sin(n * w * t[k]);
        }
    }
    harmonicFit fit;
    fit.coefficients = A.colPivHouseholderQr().solve(records);
    fit.residualRms = std::sqrt((A * fit.coefficients - records).squaredNorm() / records.size());
    return fit;
}

// The period in [lo, hi] whose harmonics fit the records best: a scan, then a golden-section search
// about the best point of it.
double bestFitPeriod(const std::vector<double>& t, const Eigen::MatrixXd& records, double lo, double hi)
{
    const auto misfit = [&](double T) { return fitHarmonics(t, records, T).residualRms; };
    constexpr int samples = 81;
    double best = lo, bestMisfit = misfit(lo);
    for (int i = 1; i < samples; ++i)
    {
        const double T = lo + (hi - lo) * i / (samples - 1);
        if (const double m = misfit(T); m < bestMisfit) best = T, bestMisfit = m;
    }
    const double step = (hi - lo) / (samples - 1), r = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = std::max(lo, best - step), d = std::min(hi, best + step);
    double b = d - r * (d - a), c = a + r * (d - a);
    double misfitB = misfit(b), misfitC = misfit(c);
    for (int i = 0; i < 60; ++i)
    {
        // Keep the bracket's inner point on the side that fits better: one new fit a step
        if (misfitB < misfitC)
        {
            d = c;
            c = b, misfitC = misfitB;
            b = d - r * (d - a), misfitB = misfit(b);
        }
        else
        {
            a = b;
            b = c, misfitB = misfitC;
            c = a + r * (d - a), misfitC = misfit(c);
        }
    }
    return 0.5 * (a + d);
}

// k of w^2 = g k tanh(k h), by Newton's method from the deep-water root
double wavenumber(double period, double depth)
{
    constexpr double g = 9.81;
    const double w = 2.0 * M_PI / period;
    double k = std::max(w * w / g, w / std::sqrt(g * depth));
    for (int i = 0; i < 50; ++i)
    {
        const double th = std::tanh(k * depth);
        const double f = g * k * th - w * w, df = g * th + g * k * depth * (1.0 - th * th);
        k -= f / df;
    }
    return k;
}

// The records of one waveGauges file, over a time window
struct gaugeRecords
{
    fs::path file;
    std::vector<double> x;              // each gauge's position [m]
    std::vector<double> t;              // the samples' times in the window [s]
    std::vector<std::vector<double>> y; // y[gauge][sample]: the surface height [m]
};

// The first surfaceHeight.dat under CASE/postProcessing with a gauge at x = gaugeX; its file is
// empty if there is none.
gaugeRecords readGauges(const fs::path& caseDir, double gaugeX, double start, double end)
{
    for (const auto& dir : fs::directory_iterator(caseDir / "postProcessing"))
    {
        gaugeRecords g;
        const fs::path file = dir.path() / "0" / "surfaceHeight.dat";
        if (!fs::exists(file)) continue;
        std::ifstream in(file);
        std::string line;
        // The header names the columns "y(x = X m) [m]"
        while (std::getline(in, line))
        {
            if (line.rfind("# Time", 0) == 0)
            {
                std::istringstream h(line.substr(2));
                std::string cell;
                for (int c = 0; std::getline(h, cell, '\t'); ++c)
                    if (const auto p = cell.find("x = "); c > 0 && p != std::string::npos)
                        g.x.push_back(std::stod(cell.substr(p + 4)));
                g.y.resize(g.x.size());
                continue;
            }
            if (line.empty() || line[0] == '#' || g.x.empty()) continue;
            std::istringstream row(line);
            std::vector<double> v;
            for (std::string cell; row >> cell;) v.push_back(std::stod(cell));
            if (v.size() == g.x.size() + 1 && v[0] >= start && v[0] <= end)
            {
                g.t.push_back(v[0]);
                for (std::size_t c = 0; c < g.x.size(); ++c) g.y[c].push_back(v[c + 1]);
            }
        }
        if (std::any_of(g.x.begin(), g.x.end(), [&](double x) { return std::abs(x - gaugeX) < 1e-9; }))
        {
            g.file = file;
            return g;
        }
    }
    return {};
}

Eigen::MatrixXd asMatrix(const std::vector<std::vector<double>>& columns)
{
    Eigen::MatrixXd m(columns.front().size(), columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c)
        m.col(c) = Eigen::Map<const Eigen::VectorXd>(columns[c].data(), columns[c].size());
    return m;
}

// The gauges within half a wavelength of gaugeX: the linear wavelength at the target period and
// the mean level of the gauge at gaugeX (the surface height over a flat bed is the depth)
std::vector<std::size_t> gaugeRow(const gaugeRecords& g, std::size_t column, double targetT)
{
    double depth = 0.0;
    for (const double y : g.y[column]) depth += y / g.y[column].size();
    const double halfLength = M_PI / wavenumber(targetT, depth);
    std::vector<std::size_t> row;
    for (std::size_t c = 0; c < g.x.size(); ++c)
        if (std::abs(g.x[c] - g.x[column]) <= halfLength) row.push_back(c);
    if (row.size() < 3)
        throw std::runtime_error("the incident wave takes at least 3 gauges within half a wavelength ("
                                 + std::to_string(halfLength) + " m) of x = " + std::to_string(g.x[column])
                                 + " m, found " + std::to_string(row.size()));
    return row;
}

// The incident and reflected first harmonics along a row of gauges
struct incidentWaveFit
{
    std::size_t gauges;
    double xMin, xMax, depth, period, wavenumber, incidentHeight, reflectedHeight;
};

incidentWaveFit fitIncidentWave(const gaugeRecords& g, const std::vector<std::size_t>& row, double targetT)
{
    std::vector<std::vector<double>> columns;
    std::vector<double> x;
    for (const std::size_t c : row)
    {
        columns.push_back(g.y[c]);
        x.push_back(g.x[c]);
    }
    const Eigen::MatrixXd records = asMatrix(columns);
    incidentWaveFit f{x.size(),
                      *std::min_element(x.begin(), x.end()),
                      *std::max_element(x.begin(), x.end()),
                      records.mean(),
                      0.0,
                      0.0,
                      0.0,
                      0.0};
    f.period = bestFitPeriod(g.t, records, 0.8 * targetT, 1.2 * targetT);
    f.wavenumber = wavenumber(f.period, f.depth);
    const harmonicFit fit = fitHarmonics(g.t, records, f.period);
    Eigen::MatrixXcd A(x.size(), 2);
    Eigen::VectorXcd Z(x.size());
    for (std::size_t c = 0; c < x.size(); ++c)
    {
        A(c, 0) = std::polar(1.0, -f.wavenumber * x[c]);
        A(c, 1) = std::polar(1.0, f.wavenumber * x[c]);
        Z(c) = fit.firstHarmonic(Eigen::Index(c));
    }
    const Eigen::VectorXcd waves = A.colPivHouseholderQr().solve(Z);
    f.incidentHeight = 2.0 * std::abs(waves(0));
    f.reflectedHeight = 2.0 * std::abs(waves(1));
    return f;
}
} // namespace

int main(int argc, char* argv[])
try
{
    if (argc < 7)
    {
        std::cerr << "Usage: waveHeight CASE GAUGE_X START END H T [maxHeightError=0.10] [maxPeriodError=0.02] "
                     "[zeroUpCrossing|firstHarmonic|incidentWave]\n";
        return 2;
    }
    const fs::path caseDir = argv[1];
    const double gaugeX = std::stod(argv[2]), start = std::stod(argv[3]), end = std::stod(argv[4]);
    const double targetH = std::stod(argv[5]), targetT = std::stod(argv[6]);
    const double maxHeightError = argc > 7 ? std::stod(argv[7]) : 0.10;
    const double maxPeriodError = argc > 8 ? std::stod(argv[8]) : 0.02;
    const std::string measure = argc > 9 ? argv[9] : "zeroUpCrossing";
    if (measure != "zeroUpCrossing" && measure != "firstHarmonic" && measure != "incidentWave")
    {
        std::cerr << "waveHeight: unknown measure '" << measure
                  << "' (expected zeroUpCrossing, firstHarmonic or incidentWave)\n";
        return 2;
    }

    const gaugeRecords gauges = readGauges(caseDir, gaugeX, start, end);
    if (gauges.file.empty() || gauges.t.size() < 10)
    {
        std::cerr << "waveHeight: no gauge at x = " << gaugeX << " with samples in the window\n";
        return 2;
    }
    const std::size_t column =
        std::find_if(gauges.x.begin(), gauges.x.end(), [&](double x) { return std::abs(x - gaugeX) < 1e-9; })
        - gauges.x.begin();
    // The gauges the measure reads must have been wet all through the window
    const auto dry = [&](std::size_t c)
    { return !std::all_of(gauges.y[c].begin(), gauges.y[c].end(), [](double v) { return std::isfinite(v); }); };
    if (dry(column))
    {
        std::cerr << "waveHeight: the gauge was dry in the window\n";
        return 1;
    }
    const std::vector<std::size_t> row =
        measure == "incidentWave" ? gaugeRow(gauges, column, targetT) : std::vector<std::size_t>{};
    for (const std::size_t c : row)
        if (dry(c))
        {
            std::cerr << "waveHeight: the gauge at x = " << gauges.x[c] << " m was dry in the window\n";
            return 1;
        }
    const std::vector<double>& t = gauges.t;
    std::vector<double> eta = gauges.y[column];
    std::cout << "gauge x = " << gaugeX << " m in " << gauges.file.string() << ", " << t.size() << " samples in ["
              << start << ", " << end << "] s\n";
    double mean = 0.0;
    for (const double e : eta) mean += e / eta.size();
    for (double& e : eta) e -= mean;

    const double band = 0.1 * targetH;
    std::vector<double> crossings, heights;
    bool below = eta[0] < -band;
    double crest = -1e300, trough = 1e300;
    for (std::size_t k = 1; k < eta.size(); ++k)
    {
        crest = std::max(crest, eta[k]);
        trough = std::min(trough, eta[k]);
        if (eta[k] < -band) below = true;
        if (below && eta[k - 1] < 0.0 && eta[k] >= 0.0)
        {
            // Up-crossing, interpolated between the samples.
            const double tc = t[k - 1] + (t[k] - t[k - 1]) * (-eta[k - 1]) / (eta[k] - eta[k - 1]);
            if (!crossings.empty()) heights.push_back(crest - trough);
            crossings.push_back(tc);
            crest = -1e300;
            trough = 1e300;
            below = false;
        }
    }
    const bool byHarmonic = measure == "firstHarmonic";
    double errH = 0.0, errT = 0.0;
    if (heights.size() < 2)
    {
        // The fit needs no crossings; the zero up-crossing measure needs two waves
        std::cerr << "waveHeight: fewer than two waves in the window by zero up-crossing\n";
        if (measure == "zeroUpCrossing") return 1;
    }
    else
    {
        double H = 0.0;
        for (const double h : heights) H += h / heights.size();
        const double T = (crossings.back() - crossings.front()) / (crossings.size() - 1);
        errH = (H - targetH) / targetH;
        errT = (T - targetT) / targetT;
        std::cout << std::setprecision(4) << "zero up-crossing: waves: " << heights.size() << "; heights [m]:";
        for (const double h : heights) std::cout << " " << h;
        std::cout << "\n  mean height " << H << " m (target " << targetH << ", " << 100 * errH << " %), period " << T
                  << " s (target " << targetT << ", " << 100 * errT << " %), mean level " << mean << " m\n";
    }

    const Eigen::MatrixXd record = Eigen::Map<const Eigen::VectorXd>(eta.data(), eta.size());
    const double fittedT = bestFitPeriod(t, record, 0.8 * targetT, 1.2 * targetT);
    const harmonicFit fit = fitHarmonics(t, record, fittedT);
    const double errH1 = (fit.firstHarmonicHeight() - targetH) / targetH, errFittedT = (fittedT - targetT) / targetT;
    std::cout << std::setprecision(4) << "first harmonic: H1 " << fit.firstHarmonicHeight() << " m (" << 100 * errH1
              << " %) at the period "
              << "that fits best, " << fittedT << " s (" << 100 * errFittedT << " %); H1 at the target period "
              << fitHarmonics(t, record, targetT).firstHarmonicHeight() << " m; rms of what the fit leaves "
              << fit.residualRms << " m\n";

    double errIncident = 0.0, errArrayT = 0.0;
    if (measure == "incidentWave")
    {
        const incidentWaveFit w = fitIncidentWave(gauges, row, targetT);
        errIncident = (w.incidentHeight - targetH) / targetH;
        errArrayT = (w.period - targetT) / targetT;
        std::cout << std::setprecision(4) << "incident wave (" << w.gauges << " gauges, x from " << w.xMin << " to "
                  << w.xMax << " m, mean depth " << w.depth << " m): H_I " << w.incidentHeight << " m ("
                  << 100 * errIncident << " %), H_R " << w.reflectedHeight << " m (R "
                  << w.reflectedHeight / w.incidentHeight << ") at the period that fits them best, " << w.period
                  << " s (" << 100 * errArrayT << " %), k " << w.wavenumber << " 1/m\n";
    }

    const bool byArray = measure == "incidentWave";
    const double heightError = byArray ? errIncident : byHarmonic ? errH1 : errH;
    const double periodError = byArray ? errArrayT : byHarmonic ? errFittedT : errT;
    const bool ok = std::abs(heightError) <= maxHeightError && std::abs(periodError) <= maxPeriodError;
    std::cout << (ok ? "PASS" : "FAIL") << " (" << measure << "): height within " << 100 * maxHeightError
              << " %, period within " << 100 * maxPeriodError << " %\n";
    return ok ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "waveHeight: " << e.what() << "\n";
    return 2;
}
