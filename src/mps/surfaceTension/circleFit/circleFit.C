#include "surfaceTension/circleFit/circleFit.H"

#include "core/parallel.H"
#include "neighbour/neighbourList.H"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mps::surfaceTensionModels
{

namespace
{
const surfaceTensionModel::table::add<circleFit> registration(
    "circleFit", "the square drop breaks up and its oscillation is too slow (doc/surfaceTension.md)");
}

circleFit::circleFit(const dictionary& dict, const context& c) : surfaceTensionModel(dict, c, 0.55)
{
    const scalar fitRadius = dict.getOrDefault<double>("fitRadius", 6.0);
    const scalar smoothingRadius = dict.getOrDefault<double>("smoothingRadius", 6.0);
    if (!(fitRadius >= 2.0 && fitRadius <= 8.0))
        dict.fail("fitRadius", "keyword 'fitRadius': expected a value in [2, 8] [l0]");
    if (!(smoothingRadius >= 0.0 && smoothingRadius <= 8.0))
        dict.fail("smoothingRadius", "keyword 'smoothingRadius': expected a value in [0, 8] [l0] (0: no smoothing)");
    fitRadius_ = fitRadius * l0_;
    smoothingRadius_ = smoothingRadius * l0_;
}

scalar circleFit::reach() const { return std::max({radius_ + l0_, fitRadius_, smoothingRadius_}); }

void circleFit::computeCurvature(particles& p, const neighbourList& list, const std::vector<std::uint8_t>& layer,
                                 std::vector<std::uint8_t>& carriers) const
{
    carriers.assign(p.size(), 0);
    auto& curvature = p.fields.get<scalar>("curvature");
    auto& normals = p.fields.get<vector>("normal");
    // The particles whose fit succeeded (a failed fit is no curvature, not kappa = 0)
    std::vector<std::uint8_t> fitted(p.size(), 0);
    const std::size_t n = p.size();
    auto isFluid = [&](std::size_t j) { return p.type[j] == particleType::fluid; };

    forEachParticle(n,
                    [&](std::size_t i)
                    {
                        const vector normal = startParticle(p, list, layer, i, curvature, normals);
                        if (normal == vector::Zero()) return;

                        // The outermost particle of each tangential bin, in units of l0.
                        const vector outward = -normal;
                        const vector tangent(-outward.y(), outward.x());
                        const int bins = static_cast<int>(std::ceil(fitRadius_ / l0_));
                        constexpr int maxBins = 2 * 8 + 1;
                        std::array<scalar, maxBins> binS{}, binH;
                        binH.fill(-std::numeric_limits<scalar>::infinity());
                        // The window is a disc of radius fitRadius. (Known limit: on a concave
                        // surface an edge bin can lose its surface particle to the disc and keep
                        // one beneath it; a rectangular window avoids that but, tried, moved the
                        // lattice-disc curvature at R = 20 l0 from 1.01 to 1.11.)
                        const scalar fit2 = fitRadius_ * fitRadius_;
                        auto consider = [&](const vector& d)
                        {
                            if (d.squaredNorm() > fit2) return;
                            const scalar s = d.dot(tangent) / l0_;
                            const scalar h = d.dot(outward) / l0_;
                            const int b = static_cast<int>(std::lround(s)) + bins;
                            if (b < 0 || b > 2 * bins) return;
                            if (h > binH[b])
                            {
                                binH[b] = h;
                                binS[b] = s;
                            }
                        };
                        consider(vector::Zero());
                        for (const std::int32_t j : list.neighbours(i))
                            if (isFluid(j)) consider(p.position[j] - p.position[i]);
                        // Only the contour carries the force: a layer particle with another more than l0/2
                        // further out in its own bin lies under the surface, not on it. Without this rule the
                        // force per unit length grows with the roughness of the surface, and drop oscillations
                        // grow until the drop breaks up.
                        const bool onContour = !(binH[bins] > 0.5);

                        Eigen::Matrix3d normalMatrix = Eigen::Matrix3d::Zero();
                        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
                        int points = 0;
                        for (int b = 0; b <= 2 * bins; ++b)
                        {
                            if (!std::isfinite(binH[b])) continue;
                            const Eigen::Vector3d row(binS[b] * binS[b] + binH[b] * binH[b], binS[b], 1.0);
                            normalMatrix += row * row.transpose();
                            rhs -= row * binH[b];
                            ++points;
                        }
                        if (points < 3) return;
                        const Eigen::Vector3d x = normalMatrix.ldlt().solve(rhs);
                        const scalar q = 1.0 + x[1] * x[1] - 4.0 * x[0] * x[2];
                        if (!(q > 0.0)) return;
                        const scalar kappaCentres = 2.0 * x[0] / std::sqrt(q); // [1/l0]
                        const scalar denominator = 1.0 + 0.5 * kappaCentres;
                        // A radius of the centres' contour under l0 is noise, not a surface.
                        const scalar kappa = std::clamp(kappaCentres / std::max(denominator, 0.5), -1.0, 1.0);
                        curvature[i] = kappa / l0_;
                        fitted[i] = 1;
                        carriers[i] = onContour;
                    });

    // Average over the layer within smoothingRadius (hat weight), which spans a longer arc than
    // one fit and so sees curvature below the lattice's resolution.
    if (smoothingRadius_ > 0.0)
    {
        // The average reads the neighbours' fits: a halo copy's are its owner's
        updateHalo(curvature);
        updateHalo(fitted);
        const std::vector<scalar> raw(curvature);
        forEachParticle(n,
                        [&](std::size_t i)
                        {
                            if (!fitted[i]) return;
                            scalar sum = raw[i], weights = 1.0;
                            for (const std::int32_t j : list.neighbours(i))
                            {
                                if (!fitted[j]) continue;
                                const scalar r = (p.position[j] - p.position[i]).norm();
                                if (r >= smoothingRadius_) continue;
                                const scalar w = 1.0 - r / smoothingRadius_;
                                sum += w * raw[j];
                                weights += w;
                            }
                            curvature[i] = sum / weights;
                        });
    }
}

} // namespace mps::surfaceTensionModels
