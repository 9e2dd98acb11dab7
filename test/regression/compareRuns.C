// A run over several MPI ranks against the serial run of the same case, at every time the serial
// run wrote: the same particles (the count exact, every id once), the surge front and the bottom
// pressure within a relative tolerance, and the largest particle-by-particle differences printed.
//
//     compareRuns SERIAL_CASE PARALLEL_CASE [tolerance=0.005] [checked=front,bottomPressure] [until=inf]
//
// The front is the leading edge of the water on the floor (as damBreakFront: the largest x of the
// fluid in the three lowest rows, plus l0/2); the bottom pressure the mean pressure of the fluid
// particles in the lowest row; `checked` says which of them must agree (both are printed). The
// front of a dam break stays within the PPE solve's round-off while single particles, and the
// pressure under the surge, part by more after the impact on the wall: the serial run with a PPE
// tolerance 10 % tighter does the same (doc/parallel.md). Exits 1 when a time is missing, a
// particle is lost or doubled, or a checked figure differs by more than the tolerance at a time up
// to `until` (the figures of later times are printed, not judged). Still water's pressure is noise
// of +-15 % from step to step, which parts the two runs after about 0.6 s as it parts two serial
// runs whose PPE tolerances differ by 10 % (doc/parallel.md).
#include "core/particles.H"
#include "io/particleFile.H"
#include "io/timeDirectories.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>

using namespace mps;

namespace
{

struct figures
{
    double front = 0.0;
    double bottomPressure = 0.0;
};

figures measure(const particles& p, double floorY, double l0)
{
    figures f;
    double front = -std::numeric_limits<double>::infinity(), sum = 0.0;
    std::size_t bottom = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        const double y = p.position[i].y();
        if (y < floorY + 3.0 * l0) front = std::max(front, p.position[i].x());
        if (y < floorY + 0.5 * l0)
        {
            sum += p.pressure[i];
            ++bottom;
        }
    }
    f.front = front + 0.5 * l0;
    f.bottomPressure = bottom ? sum / double(bottom) : 0.0;
    return f;
}

} // namespace

int main(int argc, char* argv[])
try
{
    if (argc < 3)
    {
        std::cerr << "Usage: compareRuns SERIAL_CASE PARALLEL_CASE [tolerance=0.005] [checked=front,bottomPressure] "
                     "[until=inf]\n";
        return 2;
    }
    const std::filesystem::path serialCase = argv[1], parallelCase = argv[2];
    const double tolerance = argc > 3 ? std::stod(argv[3]) : 0.005;
    const std::string checked = argc > 4 ? argv[4] : "front,bottomPressure";
    const bool checkFront = checked.find("front") != std::string::npos;
    const bool checkPressure = checked.find("bottomPressure") != std::string::npos;
    if (!checkFront && !checkPressure) throw std::runtime_error("checked: front, bottomPressure or both");
    const double until = argc > 5 ? std::stod(argv[5]) : std::numeric_limits<double>::infinity();
    const auto serialTimes = listTimeDirectories(serialCase);
    const auto parallelTimes = listTimeDirectories(parallelCase);
    if (serialTimes.empty()) throw std::runtime_error(serialCase.string() + ": no time directories");
    particleFileInfo info;
    const particles initial =
        readParticleFile(serialCase / serialTimes.front().name / serialTimes.front().particleFile, info);
    const double l0 = info.particleSpacing;
    double floorY = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < initial.size(); ++i)
        if (initial.type[i] == particleType::fluid) floorY = std::min(floorY, initial.position[i].y());

    bool ok = true;
    double worstFront = 0.0, worstPressure = 0.0;
    std::size_t compared = 0;
    std::cout << "time    particles  front serial / parallel [m]   bottom p serial / parallel [Pa]   "
                 "largest |dx|/l0   |du|/umax   |dp|/pmax\n";
    for (const timeDirectory& t : serialTimes)
    {
        const auto other = std::find_if(parallelTimes.begin(), parallelTimes.end(),
                                        [&](const timeDirectory& d) { return d.name == t.name; });
        if (other == parallelTimes.end())
        {
            std::cout << t.name << ": not written by the parallel run\n";
            ok = false;
            continue;
        }
        particleFileInfo ia, ib;
        const particles a = readParticleFile(serialCase / t.name / t.particleFile, ia);
        const particles b = readParticleFile(parallelCase / other->name / other->particleFile, ib);
        std::map<std::int64_t, std::size_t> at;
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            if (!at.emplace(b.id[i], i).second)
            {
                std::cout << t.name << ": particle " << b.id[i] << " written twice by the parallel run\n";
                ok = false;
            }
        }
        double dx = 0.0, du = 0.0, dp = 0.0, umax = 0.0, pmax = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            umax = std::max(umax, a.velocity[i].norm());
            pmax = std::max(pmax, std::abs(a.pressure[i]));
            const auto j = at.find(a.id[i]);
            if (j == at.end())
            {
                std::cout << t.name << ": particle " << a.id[i] << " lost by the parallel run\n";
                ok = false;
                continue;
            }
            dx = std::max(dx, (a.position[i] - b.position[j->second]).norm());
            du = std::max(du, (a.velocity[i] - b.velocity[j->second]).norm());
            dp = std::max(dp, std::abs(a.pressure[i] - b.pressure[j->second]));
        }
        if (a.size() != b.size())
        {
            std::cout << t.name << ": " << a.size() << " particles serial, " << b.size() << " parallel\n";
            ok = false;
        }
        const figures fa = measure(a, floorY, l0), fb = measure(b, floorY, l0);
        const double frontError = std::abs(fb.front - fa.front) / std::abs(fa.front);
        const double pressureError = fa.bottomPressure != 0.0
                                         ? std::abs(fb.bottomPressure - fa.bottomPressure) / std::abs(fa.bottomPressure)
                                         : std::abs(fb.bottomPressure);
        const bool judged = t.value <= until * (1.0 + 1e-12);
        if (judged && checkFront) worstFront = std::max(worstFront, frontError);
        if (judged && checkPressure) worstPressure = std::max(worstPressure, pressureError);
        std::cout << t.name << "  " << a.size() << "  " << fa.front << " / " << fb.front << "   " << fa.bottomPressure
                  << " / " << fb.bottomPressure << "   " << dx / l0 << "   " << (umax > 0 ? du / umax : du) << "   "
                  << (pmax > 0 ? dp / pmax : dp) << "\n";
        ok = ok
             && (!judged
                 || ((!checkFront || frontError <= tolerance) && (!checkPressure || pressureError <= tolerance)));
        ++compared;
    }
    std::cout << compared << " times compared (" << checked << " judged to time " << until
              << "): largest relative difference of the front " << worstFront << ", of the bottom pressure "
              << worstPressure << " (tolerance " << tolerance << ")\n"
              << (ok ? "PASS" : "FAIL") << " (compareRuns)\n";
    return ok ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "compareRuns: " << e.what() << "\n";
    return 2;
}
