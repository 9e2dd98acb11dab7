// Compares two particle files particle by particle (matched by id): positions, velocities and
// pressures. Used to check that a stopped and restarted run ends where an uninterrupted one does,
// and that a run over several MPI ranks is the serial one.
//
//     compareStates A.vtp|A.pvtp B.vtp|B.pvtp [tolerance=1e-12] [-fields]
//
// The tolerance is relative: position differences are divided by l0, velocities by the largest
// speed, pressures by the largest pressure. With -fields also the free-surface flags and every
// other field of A: a flag (spray, surfaceLayer) must be the same on every particle, a value is
// held to the tolerance relative to its largest magnitude. Exits 1 when any difference exceeds it.
#include "io/particleFile.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <unordered_map>

using namespace mps;

int main(int argc, char* argv[])
try
{
    if (argc < 3)
    {
        std::cerr << "Usage: compareStates A.vtp B.vtp [tolerance=1e-12] [-fields]\n";
        return 2;
    }
    const double tolerance = argc > 3 ? std::stod(argv[3]) : 1e-12;
    const bool fields = argc > 4 && std::string(argv[4]) == "-fields";
    particleFileInfo infoA, infoB;
    const particles a = readParticleFile(argv[1], infoA);
    const particles b = readParticleFile(argv[2], infoB);
    if (a.size() != b.size())
    {
        std::cout << "different particle counts: " << a.size() << " and " << b.size() << '\n';
        return 1;
    }
    std::unordered_map<std::int64_t, std::size_t> indexOf;
    for (std::size_t j = 0; j < b.size(); ++j) indexOf[b.id[j]] = j;

    double speedScale = 0.0, pressureScale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        speedScale = std::max(speedScale, a.velocity[i].norm());
        pressureScale = std::max(pressureScale, std::abs(a.pressure[i]));
    }
    double dx = 0.0, du = 0.0, dp = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const auto it = indexOf.find(a.id[i]);
        if (it == indexOf.end())
        {
            std::cout << "particle id " << a.id[i] << " is missing from " << argv[2] << '\n';
            return 1;
        }
        const std::size_t j = it->second;
        dx = std::max(dx, (a.position[i] - b.position[j]).norm() / infoA.particleSpacing);
        du = std::max(du, (a.velocity[i] - b.velocity[j]).norm() / std::max(speedScale, 1e-300));
        dp = std::max(dp, std::abs(a.pressure[i] - b.pressure[j]) / std::max(pressureScale, 1e-300));
    }
    std::cout << a.size() << " particles; largest relative differences: position " << dx << ", velocity " << du
              << ", pressure " << dp << " (tolerance " << tolerance << ")\n";
    bool same = std::max({dx, du, dp}) <= tolerance;
    if (fields)
    {
        // The flags: particles that differ. The values: the largest difference over the largest magnitude.
        auto flags =
            [&](const std::string& name, const std::vector<std::uint8_t>& fa, const std::vector<std::uint8_t>& fb)
        {
            std::size_t differ = 0, set = 0;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                differ += fa[i] != fb[indexOf.at(a.id[i])];
                set += fa[i] != 0;
            }
            std::cout << "  " << name << ": " << set << " set, " << differ << " differ\n";
            same = same && differ == 0;
        };
        auto values = [&](const std::string& name, const auto& fa, const auto& fb, auto&& magnitude)
        {
            double scale = 0.0, largest = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i) scale = std::max(scale, magnitude(fa[i]));
            for (std::size_t i = 0; i < a.size(); ++i)
                largest = std::max(largest, magnitude(fa[i] - fb[indexOf.at(a.id[i])]) / std::max(scale, 1e-300));
            std::cout << "  " << name << ": largest relative difference " << largest << "\n";
            same = same && largest <= tolerance;
        };
        // B's field of A's name and type
        auto inB = [&]<class T>(const std::string& name, const std::vector<T>&) -> const std::vector<T>&
        {
            const auto* fb = b.fields.find<T>(name);
            if (!fb) throw std::runtime_error(std::string(argv[2]) + ": no field " + name);
            return *fb;
        };
        flags("freeSurface", a.freeSurface, b.freeSurface);
        for (const std::string& name : a.fields.writtenNames())
        {
            if (const auto* fa = a.fields.find<std::uint8_t>(name))
                flags(name, *fa, inB(name, *fa));
            else if (const auto* fa = a.fields.find<scalar>(name))
                values(name, *fa, inB(name, *fa), [](scalar x) { return std::abs(x); });
            else if (const auto* fa = a.fields.find<vector>(name))
                values(name, *fa, inB(name, *fa), [](const vector& x) { return x.norm(); });
        }
    }
    return same ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "compareStates: " << e.what() << '\n';
    return 2;
}
