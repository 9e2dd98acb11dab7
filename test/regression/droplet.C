// Checks of 2D drops under surface tension (refdata/droplet_reference.md):
//
//     droplet laplace CASE [window=2e-3] [maxDeviation=0.10]
//     droplet oscillation CASE SIDE [periodTolerance=0.10]
//
// laplaceControl: the same drop with surface tension off: the mean pressure deeper than 3 l0 must
// stay below maxRatio sigma / R.
//
// laplace: the pressure of the fluid particles deeper than 3 l0 (closer than R - 3 l0 to the
// centroid, R = sqrt(N l0^2 / pi)), averaged over the written times of the last `window` seconds,
// against sigma / R. Exits 1 beyond maxDeviation. Also reported: particles scattered from the
// drop (the drop is the largest set of fluid particles connected by gaps under 1.5 l0, and a
// particle farther than 3 l0 from every particle of the drop has been thrown off it; one that
// separates for a moment and rejoins has not).
//
// oscillation, relaxation: a square drop of side SIDE relaxing to a circle. The outline r(theta) is, in each
// of 72 angular sectors, the mean distance from the centroid of the particles within 0.9 l0 of the
// sector's farthest one, plus l0/2; from it the outline area,
// the mean radius and the mode-4 amplitude a4 = (1/pi) int r cos(4 theta) dtheta. The period is
// the time from the first to the third zero crossing of a4 (the first full cycle). The bulk area is the particle
// count times the area per particle l0^2 n0 / <n> of the particles deeper than 3 l0: what the
// method conserves. Exits 1 when the bulk area moves
// by more than 1 %, the final mean radius is off SIDE / sqrt(pi) by more than 2 %, the period is
// off the mode-4 value by more than periodTolerance, or a particle has left the drop. relaxation
// judges the same but for the period, which it reports.
//
// keepsSquare: the same drop with surface tension off keeps its shape: the mode-4 amplitude at the
// end is within `tolerance` of the initial one, and nothing is scattered.
#include "io/dictionary.H"
#include "io/particleFile.H"
#include "io/readPhysicalProperties.H"
#include "io/timeDirectories.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"

#include <numeric>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

using namespace mps;

namespace
{

constexpr double pi = std::numbers::pi;

struct shape
{
    vector centroid;
    double equivalentRadius; // sqrt(N l0^2 / pi)
    double area, meanRadius, a4;
    double bulkArea; // N l0^2 n0 / mean n of the particles deeper than 3 l0
    int detached;    // fluid particles outside the largest connected set
    int scattered;   // of those, farther than 3 l0 from the set
};

//- Fluid particles of the largest set connected by gaps under 1.5 l0
std::vector<std::uint8_t> mainBody(const particles& p, double l0)
{
    neighbourList list;
    list.build(p.position, 1.5 * l0);
    std::vector<std::int32_t> parent(p.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::int32_t i)
    {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        for (const std::int32_t j : list.neighbours(i))
            if (p.type[j] == particleType::fluid) parent[find(static_cast<std::int32_t>(i))] = find(j);
    }
    std::vector<int> size(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == particleType::fluid) ++size[find(static_cast<std::int32_t>(i))];
    const auto largest = static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<std::uint8_t> in(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i)
        in[i] = p.type[i] == particleType::fluid && find(static_cast<std::int32_t>(i)) == largest;
    return in;
}

shape outline(const particles& p, double l0, double n0)
{
    shape s{vector::Zero(), 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0};
    const auto body = mainBody(p, l0);
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        if (!body[i])
        {
            ++s.detached;
            double gap = 1e300;
            for (std::size_t j = 0; j < p.size(); ++j)
                if (body[j]) gap = std::min(gap, (p.position[j] - p.position[i]).norm());
            s.scattered += gap > 3.0 * l0;
            continue;
        }
        s.centroid += p.position[i];
        ++n;
    }
    s.centroid /= n;
    s.equivalentRadius = std::sqrt(n * l0 * l0 / pi);
    constexpr int sectors = 72;
    std::vector<double> r(sectors, 0.0), band(sectors, 0.0);
    std::vector<int> inBand(sectors, 0);
    auto sectorOf = [&](const vector& d)
    {
        return std::clamp(static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + pi) / (2 * pi) * sectors)), 0,
                          sectors - 1);
    };
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!body[i]) continue;
        const vector d = p.position[i] - s.centroid;
        const double distance = d.norm();
        r[sectorOf(d)] = std::max(r[sectorOf(d)], distance);
    }
    // The outline of a sector: the mean distance of its outer band (within 0.9 l0 of its farthest
    // particle), plus l0/2. A mean, not the maximum, so that a rough surface does not inflate it.
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!body[i]) continue;
        const vector d = p.position[i] - s.centroid;
        const int k = sectorOf(d);
        if (d.norm() > r[k] - 0.9 * l0)
        {
            band[k] += d.norm();
            ++inBand[k];
        }
    }
    for (int k = 0; k < sectors; ++k) r[k] = inBand[k] ? band[k] / inBand[k] + 0.5 * l0 : 0.0;
    // Bulk area: the particle count times the area per particle that the number density gives.
    double nSum = 0.0;
    int nInterior = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (body[i] && (p.position[i] - s.centroid).norm() < s.equivalentRadius - 3.0 * l0)
        {
            nSum += p.numberDensity[i];
            ++nInterior;
        }
    }
    s.bulkArea = nSum > 0.0 ? n * l0 * l0 * n0 / (nSum / nInterior) : 0.0;
    const double dTheta = 2 * pi / sectors;
    for (int k = 0; k < sectors; ++k)
    {
        const double theta = -pi + (k + 0.5) * dTheta;
        s.area += 0.5 * r[k] * r[k] * dTheta;
        s.meanRadius += r[k] / sectors;
        s.a4 += r[k] * std::cos(4 * theta) * dTheta / pi;
    }
    return s;
}

struct sample
{
    double t;
    particles p;
};

//- n0 of the case's number-density radius
double referenceDensity(const std::filesystem::path& caseDir, double l0)
{
    return kernel::discretisation::read(dictionary::read(caseDir, "system/mpsSchemes"), l0).numberDensity.n0;
}

std::vector<sample> readTimes(const std::filesystem::path& caseDir, double& l0)
{
    std::vector<sample> out;
    for (const auto& dir : listTimeDirectories(caseDir))
    {
        particleFileInfo info;
        out.push_back({dir.value, readParticleFile(caseDir / dir.name / dir.particleFile, info)});
        l0 = info.particleSpacing;
    }
    if (out.size() < 3) throw std::runtime_error(caseDir.string() + ": fewer than three written times");
    return out;
}

int laplace(const std::filesystem::path& caseDir, double window, double maxDeviation, bool control = false)
{
    const physicalProperties props = readPhysicalProperties(caseDir);
    double l0 = 0.0;
    const auto times = readTimes(caseDir, l0);
    const double n0 = referenceDensity(caseDir, l0);
    const double tEnd = times.back().t;
    double sum = 0.0;
    long count = 0;
    int scattered = 0, detached = 0, averaged = 0;
    double layerKappaR = 0.0;
    long layerCount = 0;
    double R = 0.0;
    for (const auto& s : times)
    {
        const shape o = outline(s.p, l0, n0);
        scattered = std::max(scattered, o.scattered);
        detached = std::max(detached, o.detached);
        if (s.t < tEnd - window - 1e-15) continue;
        R = o.equivalentRadius;
        for (std::size_t i = 0; i < s.p.size(); ++i)
        {
            if (s.p.type[i] == particleType::fluid && (s.p.position[i] - o.centroid).norm() < R - 3.0 * l0)
            {
                sum += s.p.pressure[i];
                ++count;
            }
        }
        ++averaged;
        const auto* curvature = s.p.fields.find<scalar>("curvature");
        const auto* layer = s.p.fields.find<std::uint8_t>("surfaceLayer");
        if (curvature && layer)
        {
            for (std::size_t i = 0; i < s.p.size(); ++i)
            {
                if (!(*layer)[i]) continue;
                layerKappaR += (*curvature)[i] * R;
                ++layerCount;
            }
        }
    }
    const double p = sum / count;
    const double exact = props.sigma / R;
    const double deviation = (p - exact) / exact;
    std::cout << "Static drop: R = " << R / l0 << " l0 (" << R << " m), sigma = " << props.sigma << " N/m\n"
              << "  mean pressure deeper than 3 l0, " << averaged << " written times in the last " << window
              << " s: " << p << " Pa; sigma/R = " << exact << " Pa; deviation " << std::showpos << std::fixed
              << std::setprecision(2) << 100.0 * deviation << std::noshowpos << " % (limit " << 100.0 * maxDeviation
              << " %)\n"
              << "  particles scattered (more than 3 l0 from the drop): " << scattered
              << "; detached for a moment (gap over 1.5 l0): " << detached << " (largest numbers at a written time)\n";
    if (layerCount > 0)
    {
        std::cout << "  surface layer: " << double(layerCount) / averaged
                  << " particles (perimeter 2 pi R = " << 2 * pi * R / l0 << " l0), mean kappa R "
                  << layerKappaR / layerCount << '\n';
    }
    if (control)
    {
        // Surface tension off: no Laplace pressure may appear.
        std::cout << "  control (surface tension off): mean pressure / (sigma/R) = " << p / exact << " (expected below "
                  << maxDeviation << ")\n";
        return std::abs(p / exact) <= maxDeviation ? 0 : 1;
    }
    return std::abs(deviation) <= maxDeviation ? 0 : 1;
}

enum class squareCheck
{
    oscillation, // area, radius, period and scatter judged
    relaxation,  // area, radius and scatter judged, the period reported
    keepsSquare  // no surface tension: the mode-4 amplitude stays, nothing scattered
};

int square(const std::filesystem::path& caseDir, double side, double tolerance, squareCheck check)
{
    const physicalProperties props = readPhysicalProperties(caseDir);
    double l0 = 0.0;
    const auto times = readTimes(caseDir, l0);
    const double n0 = referenceDensity(caseDir, l0);
    std::vector<double> t, a4;
    double area0 = 0.0, maxAreaChange = 0.0, outlineArea0 = 0.0, maxOutlineChange = 0.0, finalRadius = 0.0;
    int scattered = 0, detached = 0;
    std::filesystem::create_directories(caseDir / "postProcessing/dropShape/0");
    std::ofstream out(caseDir / "postProcessing/dropShape/0/dropShape.dat");
    out << "# t [s]  outline area [m^2]  mean radius [m]  a4 [m]  bulk area [m^2]\n";
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        const shape o = outline(times[k].p, l0, n0);
        if (k == 0)
        {
            // The initial lattice: l0^2 per particle.
            area0 = std::pow(o.equivalentRadius, 2) * pi;
            outlineArea0 = o.area;
        }
        if (o.bulkArea > 0.0) // 0/ from mpsParticleGen has no number density yet
            maxAreaChange = std::max(maxAreaChange, std::abs(o.bulkArea / area0 - 1.0));
        maxOutlineChange = std::max(maxOutlineChange, std::abs(o.area / outlineArea0 - 1.0));
        finalRadius = o.meanRadius;
        scattered = std::max(scattered, o.scattered);
        detached = std::max(detached, o.detached);
        t.push_back(times[k].t);
        a4.push_back(o.a4);
        out << times[k].t << ' ' << o.area << ' ' << o.meanRadius << ' ' << o.a4 << ' ' << o.bulkArea << '\n';
    }
    std::vector<double> crossings;
    for (std::size_t k = 1; k < t.size(); ++k)
    {
        if ((a4[k - 1] < 0.0) != (a4[k] < 0.0))
            crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * a4[k - 1] / (a4[k - 1] - a4[k]));
    }
    const double R = side / std::sqrt(pi);
    const double omega = std::sqrt(4.0 * 15.0 * props.sigma / (props.rho * R * R * R));
    const double theory = 2 * pi / omega;
    // The first full cycle, from the first to the third zero crossing: later the deformation loses
    // its orientation (the drop turns and roughens), and crossings of a4 come from noise as much
    // as from the oscillation. The mean over all crossings is reported beside it.
    double period = 0.0, meanOverAll = 0.0;
    if (crossings.size() >= 3) period = crossings[2] - crossings[0];
    if (crossings.size() >= 3) meanOverAll = 2.0 * (crossings.back() - crossings[0]) / double(crossings.size() - 1);
    const double periodError = period > 0.0 ? period / theory - 1.0 : 1.0;
    const double radiusError = finalRadius / R - 1.0;
    std::cout << std::setprecision(4) << "Square drop: side " << side << " m = " << side / l0
              << " l0, R = a/sqrt(pi) = " << R << " m\n"
              << "  largest change of the bulk area N l0^2 n0 / <n> " << 100.0 * maxAreaChange << " % (limit 1 %); "
              << "of the outline area " << 100.0 * maxOutlineChange << " % (not judged: the outline follows the "
              << "particle-scale roughness of the surface)\n"
              << "  final mean radius " << finalRadius << " m, " << std::showpos << 100.0 * radiusError
              << std::noshowpos << " % (limit 2 %)\n"
              << "  mode-4 zero crossings " << crossings.size() << " (mean spacing x 2: " << meanOverAll
              << " s); first period (crossings 1 to 3) " << period << " s, theory " << theory << " s, " << std::showpos
              << 100.0 * periodError << std::noshowpos << " %"
              << (check == squareCheck::oscillation ? " (limit " + std::to_string(100.0 * tolerance) + " %)" : "")
              << "\n"
              << "  particles scattered (more than 3 l0 from the drop): " << scattered
              << "; detached for a moment (gap over 1.5 l0): " << detached << '\n';
    if (check == squareCheck::keepsSquare)
    {
        const double kept = a4.back() / a4.front();
        std::cout << "  mode-4 amplitude at the end / at the start: " << kept << " (the square is kept when within "
                  << 100.0 * tolerance << " % of 1)\n";
        return std::abs(kept - 1.0) <= tolerance && scattered == 0 ? 0 : 1;
    }
    const bool shapeOk = maxAreaChange <= 0.01 && std::abs(radiusError) <= 0.02 && scattered == 0;
    if (check == squareCheck::relaxation)
    {
        std::cout << "  (period reported, not judged by this check: doc/surfaceTension.md)\n";
        return shapeOk ? 0 : 1;
    }
    return shapeOk && std::abs(periodError) <= tolerance ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
try
{
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "laplace" && argc >= 3)
        return laplace(argv[2], argc > 3 ? std::stod(argv[3]) : 2e-3, argc > 4 ? std::stod(argv[4]) : 0.10);
    if (mode == "laplaceControl" && argc >= 3)
        return laplace(argv[2], argc > 3 ? std::stod(argv[3]) : 2e-3, argc > 4 ? std::stod(argv[4]) : 0.10, true);
    if (mode == "oscillation" && argc >= 4)
        return square(argv[2], std::stod(argv[3]), argc > 4 ? std::stod(argv[4]) : 0.10, squareCheck::oscillation);
    if (mode == "relaxation" && argc >= 4) return square(argv[2], std::stod(argv[3]), 0.0, squareCheck::relaxation);
    if (mode == "keepsSquare" && argc >= 4)
        return square(argv[2], std::stod(argv[3]), argc > 4 ? std::stod(argv[4]) : 0.25, squareCheck::keepsSquare);
    std::cerr << "Usage: droplet laplace CASE [window=2e-3] [maxDeviation=0.10]\n"
                 "       droplet laplaceControl CASE [window=2e-3] [maxRatio=0.10]\n"
                 "       droplet oscillation CASE SIDE [periodTolerance=0.10]\n"
                 "       droplet relaxation CASE SIDE\n"
                 "       droplet keepsSquare CASE SIDE [tolerance=0.25]\n";
    return 2;
}
catch (const std::exception& e)
{
    std::cerr << "droplet: " << e.what() << '\n';
    return 2;
}
