#include "mpsSolver.H"

#include <algorithm>

using namespace mps;

scalar mpsSolver::listRadius() const
{
    scalar radius = std::max(disc_.largestRadius(), freeSurface_->dirichletReach());
    if (surfaceTension_)
    {
        radius = std::max({radius, surfaceTension_->reach(), freeSurface_->layerReach()});
    }
    return radius;
}

void mpsSolver::updateNeighbours(bool reorder)
{
    phaseTimers::scope timer(timers_, phaseTimers::neighbourSearch);
    const scalar radius = listRadius() + skin_;
    if (reorder)
    {
        // Cell order gives memory locality; it depends on positions and ids only (restarts are exact).
        particles_.permute(neighbourList::sortByCell(particles_.position, particles_.id, radius));
    }
    const scalar nearRadius =
        std::max({disc_.reNumberDensity, disc_.reGradient, regularisation_ ? regularisation_->reach() : 0.0}) + skin_;
    if (nearRadius < radius)
        list_.build(particles_.position, radius, nearList_, nearRadius);
    else
    {
        list_.build(particles_.position, radius);
        nearList_ = neighbourList();
    }
    listPositions_ = particles_.position;
    ++statistics_.neighbourRebuilds;
}

bool mpsSolver::neighboursOutdated() const
{
    // The Verlet list stays valid while no particle has moved more than skin/2.
    scalar maxMove2 = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        maxMove2 = std::max(maxMove2, (particles_.position[i] - listPositions_[i]).squaredNorm());
    }
    return 4.0 * maxMove2 > skin_ * skin_;
}
