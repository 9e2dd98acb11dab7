// Still water in a tank after settling: pressure against rho g (y_s - y).
//
//     hydrostaticPressure CASE [window=1.0] [maxDeviation=0.05]
//
// y_s is the top particle row at the time of the sample: the mean, over columns of width l0 in the
// middle half of the tank, of the highest fluid particle. The bottom row is the fluid particles of the lowest row at
// time 0 in the middle half of the tank, followed by id; their pressure is averaged over the
// particles and over the written times of the last `window` seconds, and compared with
// rho g (y_s - y), y their mean height. The same is reported row by row. Interior particles that
// the standard criterion n* < beta n0 flags as surface (rows 3 or more below the top) are counted
// and reported, not judged. Exits 1 when the bottom pressure deviates by more than maxDeviation.
#include "io/particleFile.H"
#include "io/readPhysicalProperties.H"
#include "io/timeDirectories.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using namespace mps;

int main(int argc, char* argv[])
try
{
    if (argc < 2)
    {
        std::cerr << "Usage: hydrostaticPressure CASE [window=1.0] [maxDeviation=0.05]\n";
        return 2;
    }
    const std::filesystem::path caseDir = argv[1];
    const double window = argc > 2 ? std::stod(argv[2]) : 1.0;
    const double maxDeviation = argc > 3 ? std::stod(argv[3]) : 0.05;

    const physicalProperties props = readPhysicalProperties(caseDir);
    const double rhoG = props.rho * props.g.norm();
    const auto times = listTimeDirectories(caseDir);
    if (times.size() < 2) throw std::runtime_error(caseDir.string() + ": fewer than two written times");

    // Rows of the initial lattice, by particle id.
    particleFileInfo info;
    const particles initial = readParticleFile(caseDir / times.front().name / times.front().particleFile, info);
    const double l0 = info.particleSpacing;
    double yMin = 1e300, yTop = -1e300, xMin = 1e300, xMax = -1e300;
    for (std::size_t i = 0; i < initial.size(); ++i)
    {
        if (initial.type[i] != particleType::fluid) continue;
        yMin = std::min(yMin, initial.position[i].y());
        yTop = std::max(yTop, initial.position[i].y());
        xMin = std::min(xMin, initial.position[i].x());
        xMax = std::max(xMax, initial.position[i].x());
    }
    const int rows = static_cast<int>(std::lround((yTop - yMin) / l0)) + 1;
    std::map<std::int64_t, int> rowOf; // middle half only
    for (std::size_t i = 0; i < initial.size(); ++i)
    {
        const double x = initial.position[i].x();
        if (initial.type[i] == particleType::fluid && x > xMin + 0.25 * (xMax - xMin)
            && x < xMax - 0.25 * (xMax - xMin))
            rowOf[initial.id[i]] = static_cast<int>(std::lround((initial.position[i].y() - yMin) / l0));
    }

    const double tEnd = times.back().value;
    std::vector<double> pSum(rows, 0.0), ySum(rows, 0.0);
    std::vector<long> samples(rows, 0);
    long interiorFlagged = 0, maxInteriorFlagged = 0, timesWithInteriorFlags = 0, averagedTimes = 0;
    double maxSpeed = 0.0, ySurfaceSum = 0.0, speedSum = 0.0;
    long speedSamples = 0;
    for (std::size_t k = 1; k < times.size(); ++k)
    {
        if (times[k].value < tEnd - window - 1e-12) continue;
        const particles p = readParticleFile(caseDir / times[k].name / times[k].particleFile, info);
        // The top particle row now.
        const int columns = static_cast<int>(std::floor(0.5 * (xMax - xMin) / l0));
        std::vector<double> top(columns, -1e300);
        const double x0 = xMin + 0.25 * (xMax - xMin);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const int c = static_cast<int>(std::floor((p.position[i].x() - x0) / l0));
            if (p.type[i] == particleType::fluid && c >= 0 && c < columns) top[c] = std::max(top[c], p.position[i].y());
        }
        double ySurface = 0.0;
        for (const double y : top) ySurface += y / columns;
        ySurfaceSum += ySurface;

        long flagged = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.type[i] != particleType::fluid) continue;
            maxSpeed = std::max(maxSpeed, p.velocity[i].norm());
            speedSum += p.velocity[i].norm();
            ++speedSamples;
            const auto it = rowOf.find(p.id[i]);
            if (it == rowOf.end()) continue;
            const int row = it->second;
            pSum[row] += p.pressure[i];
            ySum[row] += p.position[i].y();
            ++samples[row];
            if (row <= rows - 4 && p.freeSurface[i]) ++flagged;
        }
        ++averagedTimes;
        interiorFlagged += flagged;
        maxInteriorFlagged = std::max(maxInteriorFlagged, flagged);
        if (flagged > 0) ++timesWithInteriorFlags;
    }
    if (averagedTimes == 0) throw std::runtime_error("no written time in the last " + std::to_string(window) + " s");

    const double ySurface = ySurfaceSum / averagedTimes;
    std::cout << "Hydrostatic tank: " << rows << " fluid rows, l0 = " << l0 << " m; averaged over " << averagedTimes
              << " written times in [" << tEnd - window << ", " << tEnd << "] s, middle half of the tank\n"
              << "  row   depth [l0]   p [Pa]     rho g (y_s - y) [Pa]   deviation\n";
    double bottomDeviation = 0.0;
    for (int row = 0; row < rows; ++row)
    {
        if (samples[row] == 0) continue;
        const double p = pSum[row] / samples[row];
        const double y = ySum[row] / samples[row];
        const double exact = rhoG * (ySurface - y);
        const double dev = exact > 0.0 ? (p - exact) / exact : 0.0;
        if (row == 0) bottomDeviation = dev;
        if (row == 0 || row % 5 == 0 || row >= rows - 3)
            std::cout << std::setw(5) << row << std::fixed << std::setprecision(2) << std::setw(12)
                      << (ySurface - y) / l0 << std::setprecision(1) << std::setw(12) << p << std::setw(20) << exact
                      << std::setprecision(2) << std::setw(16) << std::showpos << 100.0 * dev << std::noshowpos
                      << " %\n";
    }
    std::cout << "Interior particles (3 or more rows below the top, middle half) flagged by n* < beta n0: mean "
              << static_cast<double>(interiorFlagged) / averagedTimes << " per written time, max " << maxInteriorFlagged
              << ", in " << timesWithInteriorFlags << " of " << averagedTimes << " times\n"
              << "Top particle row: mean " << std::fixed << std::setprecision(4) << ySurface << " m (initially " << yTop
              << " m)\n"
              << "Spurious fluid speed in the window: mean " << std::scientific << std::setprecision(3)
              << speedSum / speedSamples << " m/s, largest " << maxSpeed << " m/s\n"
              << "Bottom pressure deviation: " << std::fixed << std::showpos << 100.0 * bottomDeviation
              << std::noshowpos << " % (limit " << 100.0 * maxDeviation << " %)\n";
    return std::abs(bottomDeviation) <= maxDeviation ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "hydrostaticPressure: " << e.what() << '\n';
    return 2;
}
