#include "mpsSolver.H"

#include "parallel/zoltan2Partition.H"

#include <algorithm>
#include <iostream>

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

scalar mpsSolver::haloWidth() const
{
    // The output classification builds its own list, which may reach further than the step's
    scalar width = listRadius();
    if (spray_) width = std::max(width, spray_->reach());
    if (freeSurface_->hasOwnLayer()) width = std::max(width, freeSurface_->layerReach());
    return width;
}

void mpsSolver::balance()
{
    const std::int64_t mine = static_cast<std::int64_t>(particles_.owned());
    const std::int64_t largest = comm().max(mine), total = comm().sum(mine);
    const double mean = double(total) / comm().size();
    if (partitioned_ && double(largest) <= decomposition_.maxImbalance * mean) return;
    distribution_.setDecomposition(
        mps::parallel::zoltan2Partition(comm(), particles_.position, particles_.owned(), decomposition_.method));
    distribution_.migrate(particles_);
    const std::int64_t after = comm().max(static_cast<std::int64_t>(particles_.owned()));
    std::cout << (partitioned_ ? "Partitioned again" : "Partitioned") << " by Zoltan2 (" << decomposition_.method
              << ") into " << comm().size() << " sub-domains: the largest holds " << after << " of " << total
              << " particles (" << double(after) / mean << " times the mean; before: " << double(largest) / mean
              << ")\n";
    partitioned_ = true;
    ++statistics_.partitions;
}

void mpsSolver::updateNeighbours(bool reorder, bool migrate)
{
    const scalar radius = listRadius() + skin_;
    if (parallel_)
    {
        phaseTimers::scope timer(timers_, phaseTimers::migration);
        distribution_.dropHalo(particles_);
        if (migrate)
        {
            balance();
            distribution_.migrate(particles_);
        }
    }
    phaseTimers::scope timer(timers_, phaseTimers::neighbourSearch);
    if (reorder)
    {
        // Cell order gives memory locality; it depends on positions and ids only (restarts are exact).
        particles_.permute(neighbourList::sortByCell(particles_.position, particles_.id, radius));
    }
    if (parallel_)
    {
        phaseTimers::scope haloTimer(timers_, phaseTimers::migration);
        distribution_.buildHalo(particles_, haloWidth() + skin_);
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

void mpsSolver::updateHalo()
{
    if (!parallel_) return;
    phaseTimers::scope timer(timers_, phaseTimers::halo);
    distribution_.updateHalo(particles_);
}

bool mpsSolver::neighboursOutdated() const
{
    // The Verlet list stays valid while no particle has moved more than skin/2.
    // Over several ranks: on any rank (the copies move with their owners, which check them).
    scalar maxMove2 = 0.0;
    for (std::size_t i = 0; i < particles_.owned(); ++i)
    {
        maxMove2 = std::max(maxMove2, (particles_.position[i] - listPositions_[i]).squaredNorm());
    }
    return comm().any(4.0 * maxMove2 > skin_ * skin_);
}
