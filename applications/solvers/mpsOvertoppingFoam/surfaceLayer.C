#include "mpsSolver.H"

#include <algorithm>

using namespace mps;

scalar mpsSolver::listRadius() const
{
    scalar radius = disc_.largestRadius();
    if (surfaceTension_)
    {
        radius = std::max({radius, surfaceTension_->reach(), freeSurface_->layerReach()});
    }
    return radius;
}

void mpsSolver::surfaceTensionForce()
{
    if (!surfaceTension_) return;
    phaseTimers::scope timer(timers_, phaseTimers::surfaceTension);
    // The layer at the positions of the start of the step: delta0 from n, then delta1 when the
    // auxiliaryCell8 criterion selects it.
    operators::numberDensity(particles_, nearList(), disc_.reNumberDensity, particles_.numberDensity);
    freeSurface_->markFreeSurface(particles_, disc_.numberDensity.n0);
    auto& layer = particles_.fields.get<std::uint8_t>(freeSurface::freeSurfaceCriterion::layerField);
    freeSurface_->markSurfaceLayer(particles_, list_, layer);
    surfaceTension_->computeCurvature(particles_, list_, layer, tensionCarriers_);
    surfaceTension_->computeAcceleration(particles_, tensionCarriers_, props_.rho);
}

void mpsSolver::markOutputLayers()
{
    // Output-only classification, at write times, at the written positions, from the delta0 flags
    // of the step (computed at the predicted positions r*). With surface tension on, the written
    // surfaceLayer, curvature and normal are those of the start of the step that acted. The
    // 24-cell block reaches further than the step's list, so it gets a list of its own.
    // Fields left out of writeFields are not classified.
    const bool layer = freeSurface_->hasOwnLayer() && !surfaceTension_ && writes("surfaceLayer");
    const bool spray = spray_ && writes("spray");
    if (!layer && !spray) return;
    phaseTimers::scope timer(timers_, phaseTimers::surfaceClassification);
    neighbourList cellList;
    cellList.build(particles_.position, (spray ? spray_->reach() : freeSurface_->layerReach()) * (1.0 + 1e-9));
    if (layer)
        freeSurface_->markSurfaceLayer(
            particles_, cellList, particles_.fields.get<std::uint8_t>(freeSurface::freeSurfaceCriterion::layerField));
    if (spray) spray_->markSpray(particles_, cellList, particles_.fields.get<std::uint8_t>(spray_->sprayField));
}
