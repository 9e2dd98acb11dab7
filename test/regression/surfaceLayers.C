// Which particle rows of still water each free-surface criterion flags:
//
//     surfaceLayers CASE [window=0.5]
//
// For the written times of the last `window` seconds and the middle half of the tank, each fluid
// particle's row below the top is round((y_top - y) / l0), y_top the highest fluid particle of its
// column (width l0). Counts the particles flagged by delta0 (freeSurface: n* < beta n0) and by
// delta1 (surfaceLayer: auxiliaryCell8) in each row. Exits 1 unless delta1 keeps to the top two
// rows (at least 95 % of its particles in rows 0 and 1) and delta0 reaches deeper (a larger share
// of its particles below row 1 than delta1, and some in row 3 or deeper).
#include "io/particleFile.H"
#include "io/timeDirectories.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <vector>

using namespace mps;

int main(int argc, char* argv[])
try
{
    if (argc < 2)
    {
        std::cerr << "Usage: surfaceLayers CASE [window=0.5]\n";
        return 2;
    }
    const std::filesystem::path caseDir = argv[1];
    const double window = argc > 2 ? std::stod(argv[2]) : 0.5;
    const auto times = listTimeDirectories(caseDir);
    if (times.size() < 2) throw std::runtime_error(caseDir.string() + ": fewer than two written times");
    constexpr int rows = 8; // the last counts row 7 and deeper
    std::vector<double> delta0(rows, 0.0), delta1(rows, 0.0), spray(rows, 0.0);
    int samples = 0;
    double l0 = 0.0;
    for (const auto& dir : times)
    {
        if (dir.value < times.back().value - window - 1e-12 || dir.value == 0.0) continue;
        particleFileInfo info;
        const particles p = readParticleFile(caseDir / dir.name / dir.particleFile, info);
        const auto* layer = p.fields.find<std::uint8_t>("surfaceLayer");
        const auto* sprayFlags = p.fields.find<std::uint8_t>("spray");
        if (!layer)
            throw std::runtime_error(dir.name
                                     + "/particles.vtp has no 'surfaceLayer' field (freeSurface type auxiliaryCell8?)");
        l0 = info.particleSpacing;
        double xMin = 1e300, xMax = -1e300;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.type[i] != particleType::fluid) continue;
            xMin = std::min(xMin, p.position[i].x());
            xMax = std::max(xMax, p.position[i].x());
        }
        const double x0 = xMin + 0.25 * (xMax - xMin);
        const int columns = static_cast<int>(0.5 * (xMax - xMin) / l0);
        std::vector<double> top(columns, -1e300);
        auto columnOf = [&](std::size_t i) { return static_cast<int>(std::floor((p.position[i].x() - x0) / l0)); };
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const int c = columnOf(i);
            if (p.type[i] == particleType::fluid && c >= 0 && c < columns) top[c] = std::max(top[c], p.position[i].y());
        }
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const int c = columnOf(i);
            if (p.type[i] != particleType::fluid || c < 0 || c >= columns) continue;
            const int row = std::min(rows - 1, static_cast<int>(std::lround((top[c] - p.position[i].y()) / l0)));
            delta0[row] += p.freeSurface[i];
            delta1[row] += (*layer)[i];
            if (sprayFlags) spray[row] += (*sprayFlags)[i];
        }
        ++samples;
    }
    if (samples == 0) throw std::runtime_error("no written time in the window");

    auto total = [](const std::vector<double>& v)
    {
        double s = 0;
        for (double x : v) s += x;
        return s;
    };
    auto below1 = [&](const std::vector<double>& v) { return (total(v) - v[0] - v[1]) / std::max(total(v), 1.0); };
    std::cout
        << "Particles flagged per written time, middle half of the tank, " << samples << " times, l0 = " << l0
        << " m\n  row below the top   delta0 (n* < beta n0)   delta1 (auxiliaryCell8)   spray (auxiliaryCell24)\n";
    for (int r = 0; r < rows; ++r)
        std::cout << std::setw(8) << r << (r == rows - 1 ? "+" : " ") << std::fixed << std::setprecision(2)
                  << std::setw(24) << delta0[r] / samples << std::setw(26) << delta1[r] / samples << std::setw(26)
                  << spray[r] / samples << '\n';
    double deep0 = 0.0;
    for (int r = 3; r < rows; ++r) deep0 += delta0[r];
    const double top1 = 1.0 - below1(delta1);
    std::cout << "delta1 in the top two rows: " << 100.0 * top1 << " % (at least 95 %); below row 1: delta0 "
              << 100.0 * below1(delta0) << " %, delta1 " << 100.0 * below1(delta1)
              << " %; delta0 in row 3 or deeper: " << deep0 / samples << " per time\n";
    return top1 >= 0.95 && below1(delta0) > below1(delta1) && deep0 > 0.0 ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "surfaceLayers: " << e.what() << '\n';
    return 2;
}
