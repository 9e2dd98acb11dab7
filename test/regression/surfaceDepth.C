// How deep below the free surface the particles flagged by each criterion lie, in any geometry:
//
//     surfaceDepth CASE TIME...
//
// Space not within 0.8 l0 of any particle (fluid, wall or dummy) and connected to the border of
// the domain is "outside" (a void inside the water is not), found on a grid of spacing l0/4. A particle's depth is its
// distance to the nearest outside grid point, and its row below the surface is round((depth - 0.8 l0) / l0): 0 for a
// particle on the surface of a lattice, 1 for the one beneath it. Prints, for each time, how many fluid particles
// delta0 (freeSurface), delta1 (surfaceLayer) and spray flag in each row. Reports only; judges nothing.
#include "io/particleFile.H"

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
    if (argc < 3)
    {
        std::cerr << "Usage: surfaceDepth CASE TIME...\n";
        return 2;
    }
    const std::filesystem::path caseDir = argv[1];
    constexpr int rows = 6; // the last counts row 5 and deeper
    for (int a = 2; a < argc; ++a)
    {
        particleFileInfo info;
        const particles p = readParticleFile(caseDir / argv[a] / "particles.vtp", info);
        const double l0 = info.particleSpacing, h = 0.25 * l0, reach = 0.8 * l0;
        vector lo = p.position[0], hi = p.position[0];
        for (const vector& x : p.position)
        {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        lo.array() -= 2.0 * l0;
        hi.array() += 2.0 * l0;
        const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h)) + 1;
        const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 1;
        std::vector<std::uint8_t> occupied(std::size_t(nx) * ny, 0);
        const int r = static_cast<int>(std::ceil(reach / h));
        for (const vector& x : p.position)
        {
            const int cx = static_cast<int>(std::lround((x.x() - lo.x()) / h));
            const int cy = static_cast<int>(std::lround((x.y() - lo.y()) / h));
            for (int j = std::max(0, cy - r); j <= std::min(ny - 1, cy + r); ++j)
                for (int i = std::max(0, cx - r); i <= std::min(nx - 1, cx + r); ++i)
                    if (std::hypot(lo.x() + i * h - x.x(), lo.y() + j * h - x.y()) <= reach)
                        occupied[std::size_t(j) * nx + i] = 1;
        }
        // Outside is the empty space connected to the border of the grid: a void inside the water
        // is not the free surface.
        std::vector<std::uint8_t> reached(occupied.size(), 0);
        std::vector<std::size_t> front;
        for (int i = 0; i < nx; ++i)
            for (const int j : {0, ny - 1}) front.push_back(std::size_t(j) * nx + i);
        for (int j = 0; j < ny; ++j)
            for (const int i : {0, nx - 1}) front.push_back(std::size_t(j) * nx + i);
        while (!front.empty())
        {
            const std::size_t c = front.back();
            front.pop_back();
            if (occupied[c] || reached[c]) continue;
            reached[c] = 1;
            const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
            if (i > 0) front.push_back(c - 1);
            if (i < nx - 1) front.push_back(c + 1);
            if (j > 0) front.push_back(c - nx);
            if (j < ny - 1) front.push_back(c + nx);
        }
        std::vector<vector> outside;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                if (reached[std::size_t(j) * nx + i]) outside.emplace_back(lo.x() + i * h, lo.y() + j * h);

        std::vector<int> delta0(rows, 0), delta1(rows, 0), spray(rows, 0);
        const auto* layer = p.fields.find<std::uint8_t>("surfaceLayer");
        const auto* sprayFlags = p.fields.find<std::uint8_t>("spray");
        int fluid = 0;
        for (std::size_t k = 0; k < p.size(); ++k)
        {
            if (p.type[k] != particleType::fluid) continue;
            ++fluid;
            const bool f0 = p.freeSurface[k], f1 = layer && (*layer)[k], fs = sprayFlags && (*sprayFlags)[k];
            if (!f0 && !f1 && !fs) continue;
            double depth = 1e300;
            for (const vector& o : outside) depth = std::min(depth, (o - p.position[k]).norm());
            const int row = std::clamp(static_cast<int>(std::lround((depth - reach) / l0)), 0, rows - 1);
            delta0[row] += f0;
            delta1[row] += f1;
            spray[row] += fs;
        }
        std::cout << "t = " << argv[a] << " s: " << fluid << " fluid particles; flagged by row below the surface\n"
                  << "  row      delta0   delta1   spray\n";
        for (int row = 0; row < rows; ++row)
            std::cout << std::setw(5) << row << (row == rows - 1 ? "+" : " ") << std::setw(10) << delta0[row]
                      << std::setw(9) << delta1[row] << std::setw(8) << spray[row] << '\n';
    }
    return 0;
}
catch (const std::exception& e)
{
    std::cerr << "surfaceDepth: " << e.what() << '\n';
    return 2;
}
