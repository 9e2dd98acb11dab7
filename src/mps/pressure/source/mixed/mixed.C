#include "pressure/source/mixed/mixed.H"

#include "operators/operators.H"

#include <cmath>

namespace mps::ppeSources
{

namespace
{
const ppeSource::table::add<mixed> registration("mixed");
//- The corrected divergence falls back to the MPS one where the stencil's moment matrix has an
//  eigenvalue under this fraction of the lattice value (the corrected gradient's default)
constexpr scalar conditionLimit = 0.1;
} // namespace

mixed::mixed(const dictionary& dict, const kernel::discretisation& disc)
    : ppeSource(disc), weight_(dict.getOrDefault<double>("mixedWeight", 0.01)),
      timeScale_(dict.getOrDefault<double>("mixedTimeScale", 0.0)), gradientRadius_(disc.reGradient),
      gradientN0_(disc.gradient.n0), volumeTimeScale_(dict.getOrDefault<double>("volumeTimeScale", 0.0))
{
    if (!(weight_ >= 0.0 && weight_ <= 1.0))
        dict.fail("mixedWeight", "keyword 'mixedWeight': expected a value in [0, 1]");
    if (dict.found("mixedTimeScale"))
    {
        if (dict.found("mixedWeight"))
            dict.fail("mixedTimeScale",
                      "keyword 'mixedTimeScale': give either mixedWeight or mixedTimeScale, not both");
        if (!(timeScale_ > 0.0 && std::isfinite(timeScale_)))
            dict.fail("mixedTimeScale", "keyword 'mixedTimeScale': expected a time > 0 [s]");
    }
    if (dict.found("volumeTimeScale") && !(volumeTimeScale_ > 0.0 && std::isfinite(volumeTimeScale_)))
        dict.fail("volumeTimeScale", "keyword 'volumeTimeScale': expected a time > 0 [s]");
    const std::string divergence = dict.getOrDefault<std::string>("divergence", "standard");
    if (divergence != "standard" && divergence != "corrected")
        dict.fail("divergence", "keyword 'divergence': expected standard or corrected, not '" + divergence + "'");
    correctedDivergence_ = divergence == "corrected";
}

void mixed::prepare(const particles& p, const neighbourList& list)
{
    velocityDivergence(p, list, p.velocity, divergence_);
    if (volumeTimeScale_ == 0.0) return;
    // The free-surface particles' n* < n0 is the surface's geometry, not the water's volume
    scalar sum = 0.0;
    std::size_t interior = 0;
    for (std::size_t i = 0; i < p.owned(); ++i)
        if (p.type[i] == particleType::fluid && !p.freeSurface[i])
        {
            sum += densityError(p, i);
            ++interior;
        }
    meanDensityError_ = interior ? sum / scalar(interior) : 0.0;
}

void mixed::velocityDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                               std::vector<scalar>& result) const
{
    if (correctedDivergence_)
        operators::correctedDivergence(p, list, u, gradientRadius_, gradientN0_, conditionLimit, result);
    else
        operators::divergence(p, list, u, gradientRadius_, gradientN0_, result);
}

} // namespace mps::ppeSources
