#include "surfaceTension/nomura/nomura.H"

#include "core/parallel.H"
#include "neighbour/neighbourList.H"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mps::surfaceTensionModels
{

namespace
{
const surfaceTensionModel::table::add<nomura> registration("nomura");
}

nomura::nomura(const dictionary& dict, const context& c)
    : surfaceTensionModel(dict, c, c.auxiliaryCellLayer ? 0.8 : 1.55), flatCount_(flatSurfaceCount(radius_, l0_))
{
}

int nomura::flatSurfaceCount(scalar radius, scalar l0)
{
    // Half lattice y <= 0 around the origin, wide enough that every neighbour of the origin has
    // its full count.
    const scalar re = radius / l0;
    const int k = static_cast<int>(std::ceil(2.0 * re)) + 1;
    const scalar re2 = re * re * (1.0 + 1e-12);
    auto count = [&](int x0, int y0)
    {
        int n = 0;
        for (int y = -k; y <= 0; ++y)
            for (int x = -k; x <= k; ++x)
                if ((x != x0 || y != y0) && scalar((x - x0) * (x - x0) + (y - y0) * (y - y0)) <= re2) ++n;
        return n;
    };
    const int own = count(0, 0);
    int n2 = 0;
    const int r = static_cast<int>(std::ceil(re));
    for (int y = -r; y <= 0; ++y)
        for (int x = -r; x <= r; ++x)
            if ((x != 0 || y != 0) && scalar(x * x + y * y) <= re2 && count(x, y) >= own) ++n2;
    return n2;
}

std::string nomura::description() const
{
    return surfaceTensionModel::description() + ", n_flat = " + std::to_string(flatCount_);
}

void nomura::computeCurvature(particles& p, const neighbourList& list, const std::vector<std::uint8_t>& layer,
                              std::vector<std::uint8_t>& carriers) const
{
    carriers.assign(p.size(), 0);
    auto& curvature = p.fields.get<scalar>("curvature");
    auto& normals = p.fields.get<vector>("normal");
    const std::size_t n = p.size();
    const scalar re2 = radius_ * radius_ * (1.0 + 1e-12);
    auto isFluid = [&](std::size_t j) { return p.type[j] == particleType::fluid; };

    // n_st1 of every fluid particle: each particle compares its neighbours' counts with its own.
    std::vector<int> count1(n, 0);
    forEachParticle(n,
                    [&](std::size_t i)
                    {
                        if (!isFluid(i)) return;
                        int c = 0;
                        for (const std::int32_t j : list.neighbours(i))
                            c += isFluid(j) && (p.position[j] - p.position[i]).squaredNorm() <= re2;
                        count1[i] = c;
                    });
    // n_st2 compares with the neighbours' own counts: a halo copy's is its owner's
    updateHalo(count1);

    forEachParticle(n,
                    [&](std::size_t i)
                    {
                        const vector normal = startParticle(p, list, layer, i, curvature, normals);
                        if (normal == vector::Zero()) return;
                        int count2 = 0;
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            count2 += isFluid(j) && (p.position[j] - p.position[i]).squaredNorm() <= re2
                                      && count1[j] >= count1[i];
                        }
                        const scalar theta = std::min(scalar(count2) / flatCount_, 2.0) * 0.5 * std::numbers::pi;
                        curvature[i] = 2.0 * std::cos(theta) / radius_;
                        carriers[i] = 1;
                    });
}

} // namespace mps::surfaceTensionModels
