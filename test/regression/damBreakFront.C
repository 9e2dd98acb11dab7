// Surge-front position of a dam-break run against Koshizuka & Oka (1996).
//
//     damBreakFront CASE REFERENCE.csv [shift=0.175] [maxRms=0.10]
//
// The front is the leading edge of the water on the floor: the largest x of the fluid particles in
// the three lowest particle rows, plus l0/2 (a particle stands for a square of side l0). In
// dimensionless form Z = x/L and T = t sqrt(2g/L), L the initial column width (the fluid's extent
// at time 0). Experimental columns are released with a delay, so the simulation at T - shift is
// compared with the experiment at T, for the reference points with 0.5 <= T <= 3. Writes the
// simulated front to CASE/postProcessing/surgeFront/0/surgeFront.dat; exits 1 when the RMS
// relative deviation exceeds maxRms.
#include "io/particleFile.H"
#include "io/readPhysicalProperties.H"
#include "io/timeDirectories.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace mps;

namespace
{

struct frontSample
{
    double t, x;
};

double leadingEdge(const particles& p, double floorY, double l0)
{
    double front = -1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] == particleType::fluid && p.position[i].y() < floorY + 3.0 * l0)
            front = std::max(front, p.position[i].x());
    }
    return front + 0.5 * l0;
}

std::vector<std::pair<double, double>> readReference(const std::string& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot open the reference data");
    std::vector<std::pair<double, double>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream s(line);
        double T, Z;
        if (s >> T >> Z) rows.emplace_back(T, Z);
    }
    return rows;
}

} // namespace

int main(int argc, char* argv[])
try
{
    if (argc < 3)
    {
        std::cerr << "Usage: damBreakFront CASE REFERENCE.csv [shift=0.175] [maxRms=0.10]\n";
        return 2;
    }
    const std::filesystem::path caseDir = argv[1];
    const auto reference = readReference(argv[2]);
    const double shift = argc > 3 ? std::stod(argv[3]) : 0.175;
    const double maxRms = argc > 4 ? std::stod(argv[4]) : 0.10;

    const physicalProperties props = readPhysicalProperties(caseDir);
    const double g = props.g.norm();

    std::vector<frontSample> samples;
    double L = 0.0, floorY = 0.0, l0 = 0.0;
    for (const auto& dir : listTimeDirectories(caseDir))
    {
        particleFileInfo info;
        const particles p = readParticleFile(caseDir / dir.name / dir.particleFile, info);
        if (samples.empty())
        {
            l0 = info.particleSpacing;
            double xMin = 1e300, xMax = -1e300, yMin = 1e300;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                if (p.type[i] != particleType::fluid) continue;
                xMin = std::min(xMin, p.position[i].x());
                xMax = std::max(xMax, p.position[i].x());
                yMin = std::min(yMin, p.position[i].y());
            }
            L = xMax - xMin + l0;
            floorY = yMin - 0.5 * l0;
        }
        samples.push_back({dir.value, leadingEdge(p, floorY, l0)});
    }
    if (samples.size() < 2) throw std::runtime_error(caseDir.string() + ": fewer than two written times");

    const double timeScale = std::sqrt(2.0 * g / L);
    std::filesystem::create_directories(caseDir / "postProcessing/surgeFront/0");
    std::ofstream out(caseDir / "postProcessing/surgeFront/0/surgeFront.dat");
    out << "# leading edge of the water on the floor; L = " << L << " m, T = t sqrt(2g/L), Z = x/L\n"
        << "# t [s]  T [-]  Z [-]\n";
    for (const auto& s : samples) out << s.t << ' ' << s.t * timeScale << ' ' << s.x / L << '\n';

    auto simulatedZ = [&](double T)
    {
        const double t = T / timeScale;
        for (std::size_t k = 1; k < samples.size(); ++k)
        {
            if (samples[k].t >= t)
            {
                const auto& a = samples[k - 1];
                const auto& b = samples[k];
                return (a.x + (b.x - a.x) * (t - a.t) / (b.t - a.t)) / L;
            }
        }
        throw std::runtime_error("the run ends at T = " + std::to_string(samples.back().t * timeScale)
                                 + ", before the reference's T = " + std::to_string(T + shift));
    };

    std::cout << "Dam break: L = " << L << " m, l0 = " << l0 << " m, shift " << shift << " in T\n"
              << "     T   Z(experiment)   Z(MPS, T - shift)   deviation\n";
    double sum = 0.0;
    int n = 0;
    for (const auto& [T, Z] : reference)
    {
        if (T < 0.5 || T > 3.0) continue;
        const double z = simulatedZ(T - shift);
        const double dev = (z - Z) / Z;
        std::cout << std::fixed << std::setprecision(3) << std::setw(7) << T << std::setw(12) << Z << std::setw(18) << z
                  << std::setw(16) << std::showpos << 100.0 * dev << std::noshowpos << " %\n";
        sum += dev * dev;
        ++n;
    }
    const double rms = std::sqrt(sum / n);
    std::cout << "RMS relative deviation over 0.5 <= T <= 3 (" << n << " points): " << 100.0 * rms << " % (limit "
              << 100.0 * maxRms << " %)\n";
    return rms <= maxRms ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "damBreakFront: " << e.what() << '\n';
    return 2;
}
