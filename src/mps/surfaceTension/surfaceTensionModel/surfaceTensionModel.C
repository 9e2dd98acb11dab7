#include "surfaceTension/surfaceTensionModel/surfaceTensionModel.H"

#include "core/parallel.H"
#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"
#include "neighbour/neighbourList.H"

#include <cmath>
#include <numbers>

namespace mps
{

namespace
{
const surfaceTensionModel::table::add<noModel> registration("none");
}

std::unique_ptr<surfaceTensionModel> surfaceTensionModel::New(const dictionary& schemes, const context& c)
{
    return table::select(schemes, "surfaceTension", "model", "none", c);
}

surfaceTensionModel::surfaceTensionModel(const dictionary& dict, const context& c, scalar defaultLayerThickness)
    : sigma_(c.sigma), l0_(c.l0)
{
    const scalar radius = dict.getOrDefault<double>("radius", 3.1);
    const scalar layer = dict.getOrDefault<double>("layerThickness", defaultLayerThickness);
    if (!(radius >= 1.5 && radius <= 6.0)) dict.fail("radius", "keyword 'radius': expected a value in [1.5, 6] [l0]");
    if (!(layer > 0.0 && std::isfinite(layer)))
        dict.fail("layerThickness", "keyword 'layerThickness': expected a value > 0 [l0]");
    if (!(sigma_ > 0.0))
    {
        dict.fail("model", "surfaceTension model '" + dict.get<std::string>("model")
                               + "' needs a surface-tension coefficient: set 'sigma' [N/m] in "
                                 "constant/transportProperties");
    }
    radius_ = radius * l0_;
    layerThickness_ = layer * l0_;
}

scalar surfaceTensionModel::capillaryDeltaT(scalar rho) const
{
    return std::sqrt(0.5 * rho * l0_ * l0_ * l0_ / (2.0 * std::numbers::pi * sigma_));
}

std::string surfaceTensionModel::description() const
{
    return name() + ", sigma = " + std::to_string(sigma_) + " N/m, re_st = " + std::to_string(radius_ / l0_)
           + " l0, d_st = " + std::to_string(layerThickness_ / l0_) + " l0";
}

vector surfaceTensionModel::countNormal(const particles& p, const neighbourList& list, std::size_t i) const
{
    const scalar re2 = radius_ * radius_ * (1.0 + 1e-12);
    vector gradient = vector::Zero();
    for (int d = 0; d < nDim; ++d)
    {
        vector offset = vector::Zero();
        offset[d] = l0_;
        int plus = 0, minus = 0;
        auto countAt = [&](std::size_t j)
        {
            plus += (p.position[j] - (p.position[i] + offset)).squaredNorm() <= re2;
            minus += (p.position[j] - (p.position[i] - offset)).squaredNorm() <= re2;
        };
        countAt(i); // particle i itself counts
        for (const std::int32_t j : list.neighbours(i))
            if (p.type[j] == particleType::fluid) countAt(j);
        gradient[d] = (plus - minus) / (2.0 * l0_);
    }
    const scalar magnitude = gradient.norm();
    if (magnitude == 0.0) return vector::Zero();
    return gradient / magnitude;
}

vector surfaceTensionModel::startParticle(const particles& p, const neighbourList& list,
                                          const std::vector<std::uint8_t>& layer, std::size_t i,
                                          std::vector<scalar>& curvature, std::vector<vector>& normals) const
{
    curvature[i] = 0.0;
    normals[i] = vector::Zero();
    if (!layer[i] || p.type[i] != particleType::fluid) return vector::Zero();
    normals[i] = countNormal(p, list, i);
    return normals[i];
}

void surfaceTensionModel::addFields(particles& p) const
{
    p.addField<std::uint8_t>(freeSurface::freeSurfaceCriterion::layerField);
    p.addField<scalar>("curvature");
    p.addField<vector>("normal");
    p.addField<vector>("surfaceTension");
}

const std::vector<vector>& surfaceTensionModel::acceleration(const particles& p) const
{
    return p.fields.get<vector>("surfaceTension");
}

void surfaceTensionModel::computeAcceleration(particles& p, const std::vector<std::uint8_t>& carriers, scalar rho) const
{
    const scalar factor = sigma_ / (rho * layerThickness_);
    const auto& curvature = p.fields.get<scalar>("curvature");
    const auto& normal = p.fields.get<vector>("normal");
    auto& acceleration = p.fields.get<vector>("surfaceTension");
    forEachParticle(
        p.size(), [&](std::size_t i)
        { acceleration[i] = carriers[i] ? vector(factor * curvature[i] * normal[i]) : vector(vector::Zero()); });
}

} // namespace mps
