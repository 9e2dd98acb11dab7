#include "mpsSolver.H"

using namespace mps;

void mpsSolver::surfaceTensionForce()
{
    if (!surfaceTension_) return;
    phaseTimers::scope timer(timers_, phaseTimers::surfaceTension);
    // The layer at the positions of the start of the step: delta0 from n, then delta1 when the
    // auxiliaryCell8 criterion selects it.
    operators::numberDensity(particles_, nearList(), disc_.reNumberDensity, particles_.numberDensity);
    freeSurface_->markFreeSurface(particles_, disc_.numberDensity.n0, list_);
    // A halo copy's flag is its owner's: the regularisation reads the neighbours' flags
    distribution_.updateHalo(particles_.freeSurface);
    auto& layer = particles_.fields.get<std::uint8_t>(freeSurface::freeSurfaceCriterion::layerField);
    freeSurface_->markSurfaceLayer(particles_, list_, layer);
    surfaceTension_->computeCurvature(particles_, list_, layer, tensionCarriers_);
    surfaceTension_->computeAcceleration(particles_, tensionCarriers_, props_.rho);
}
