// Curvature and normal on static particle sets (method.md section 4; doc/validation.md).
#include "freeSurface/auxiliaryCell8/auxiliaryCell8.H"
#include "io/dictionary.H"
#include "neighbour/neighbourList.H"
#include "operators/operators.H"
#include "surfaceTension/nomura/nomura.H"
#include "testLattice.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace mps;

namespace
{

constexpr double l0 = 0.01;

//- The defaults of system/mpsSchemes [l0]
constexpr double fitRadius = 6.0, smoothingRadius = 6.0;

//- The particles that carry the force, from the last curvatureOf
std::vector<std::uint8_t> carriers;

//- Curvature with the given model on the surface layer the solver would use: delta0
//  (n < 0.97 n0, re = 2.1 l0), then delta1 (auxiliary cells of side l0)
//  (allParticles: every particle instead)
void curvatureOf(particles& p, const std::string& model, bool allParticles = false)
{
    const std::string fit = model == "circleFit" ? ", fitRadius: " + std::to_string(fitRadius)
                                                       + ", smoothingRadius: " + std::to_string(smoothingRadius)
                                                 : "";
    const dictionary schemes = dictionary::parse(
        "surfaceTension: {model: " + model + ", radius: 3.1, layerThickness: 1.0" + fit + "}\n", "system/mpsSchemes");
    const auto model_ = surfaceTensionModel::New(schemes, {0.07, l0, true});
    const surfaceTensionModel& st = *model_;
    neighbourList list;
    list.build(p.position, st.reach() * (1 + 1e-9));
    operators::numberDensity(p, list, 2.1 * l0, p.numberDensity);
    const freeSurface::auxiliaryCell8 criterion(dictionary::parse("beta: 0.97\n", "freeSurface"), l0);
    criterion.markFreeSurface(p, kernel::computeLatticeConstants(2.1 * l0, l0).n0, list);
    st.addFields(p);
    auto& layer = p.fields.get<std::uint8_t>("surfaceLayer");
    criterion.markSurfaceLayer(p, list, layer);
    if (allParticles) std::fill(layer.begin(), layer.end(), 1);
    st.computeCurvature(p, list, layer, carriers);
}

//- Lattice points inside a circle of radius R: about pi R^2 / l0^2 particles
particles squareLatticeDisc(double R)
{
    particles p;
    const int k = static_cast<int>(std::ceil(R / l0));
    std::int64_t id = 0;
    for (int j = -k; j <= k; ++j)
        for (int i = -k; i <= k; ++i)
            if (std::hypot(i * l0, j * l0) < R) p.append(vector(i * l0, j * l0), particleType::fluid, id++, 0);
    return p;
}

//- Rings of radius (k + 1/2) l0, k = 0 .. R/l0 - 1, each with round(2 pi (k + 1/2)) particles
particles concentricRingDisc(double R)
{
    particles p;
    const int rings = static_cast<int>(std::lround(R / l0));
    std::int64_t id = 0;
    for (int k = 0; k < rings; ++k)
    {
        const double r = (k + 0.5) * l0;
        const int count = static_cast<int>(std::lround(2.0 * std::numbers::pi * (k + 0.5)));
        for (int m = 0; m < count; ++m)
        {
            const double phi = 2.0 * std::numbers::pi * (m + 0.5 * (k % 2)) / count;
            p.append(vector(r * std::cos(phi), r * std::sin(phi)), particleType::fluid, id++, 0);
        }
    }
    return p;
}

struct discStatistics
{
    double meanKappaR, scatter, normalError;
    int particles;
};

//- Over the particles that carry the force (the outermost particles of the layer)
discStatistics outerStatistics(const particles& p, double R)
{
    double sum = 0.0, sum2 = 0.0, normalError = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!carriers[i]) continue;
        const double k = p.fields.get<scalar>("curvature")[i] * R;
        sum += k;
        sum2 += k * k;
        const vector inward = -p.position[i].normalized();
        normalError =
            std::max(normalError, std::acos(std::clamp(p.fields.get<vector>("normal")[i].dot(inward), -1.0, 1.0)));
        ++n;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(sum2 / n - mean * mean, 0.0)) / std::abs(mean), normalError, n};
}

} // namespace

TEST(surfaceTension, flatLatticeCountIs17)
{
    EXPECT_EQ(surfaceTensionModels::nomura::flatSurfaceCount(3.1 * l0, l0), 17);
    EXPECT_EQ(surfaceTensionModels::nomura::flatSurfaceCount(3.1, 1.0), 17);
}

// A flat square-lattice surface: kappa = 0 for both models (nomura exactly, with the tie rule,
// for the top four rows), and the normal points straight into the liquid.
TEST(surfaceTension, flatSurfaceHasZeroCurvature)
{
    for (const auto model : {"nomura", "circleFit"})
    {
        particles p = test::squareLattice(40, 14, l0);
        // nomura on every particle (rows below the top are checked too); circleFit on the layer.
        curvatureOf(p, model, model == std::string("nomura"));
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const int ix = static_cast<int>(i % 40), iy = static_cast<int>(i / 40);
            if (ix < 10 || ix >= 30) continue;
            if (iy == 13)
            {
                EXPECT_LT(std::abs(p.fields.get<scalar>("curvature")[i]), 1e-9) << "top row, x " << ix;
                EXPECT_NEAR(p.fields.get<vector>("normal")[i].y(), -1.0, 1e-12);
            }
            if (model == std::string("nomura") && iy >= 10)
            {
                EXPECT_NEAR(p.fields.get<scalar>("curvature")[i], 0.0, 1e-9) << "row " << 13 - iy << " below the top";
            }
        }
    }
}

// Discs in two arrangements. circleFit: mean kappa R within 10 % of 1 for R = 5, 10, 20 l0 and
// scatter (std / mean) under 30 % for R >= 10 l0. nomura: measured and printed (method.md
// expects 0.95, 1.55, 2.05 on the square lattice and 0.37, 0.30, -0.14 on rings), not judged.
TEST(surfaceTension, discCurvature)
{
    std::printf("arrangement      R/l0  model      particles  mean kappa R  scatter  max normal error [deg]\n");
    for (const bool rings : {false, true})
    {
        for (const double radiusInL0 : {5.0, 10.0, 20.0})
        {
            const double R = radiusInL0 * l0;
            for (const auto model : {"nomura", "circleFit"})
            {
                particles p = rings ? concentricRingDisc(R) : squareLatticeDisc(R);
                curvatureOf(p, model);
                const auto s = outerStatistics(p, R);
                const bool fit = model == std::string("circleFit");
                std::printf("%-15s %5.0f  %-10s %9d  %12.3f  %7.3f  %8.1f\n", rings ? "rings" : "square lattice",
                            radiusInL0, fit ? "circleFit" : "nomura", s.particles, s.meanKappaR, s.scatter,
                            s.normalError * 180.0 / std::numbers::pi);
                if (fit)
                {
                    EXPECT_NEAR(s.meanKappaR, 1.0, 0.1) << (rings ? "rings" : "lattice") << ", R = " << radiusInL0;
                    if (radiusInL0 >= 10.0)
                    {
                        EXPECT_LT(s.scatter, 0.3) << (rings ? "rings" : "lattice") << ", R = " << radiusInL0;
                    }
                }
            }
        }
    }
}
