/*---------------------------------------------------------------------------*\
Class
    mps::parallel::haloExchanges

Description
    What a model needs to run over several MPI ranks when its stencil reads,
    at a neighbour, a value the model itself computed from that neighbour's
    own neighbours (a count, a gradient, a fitted curvature). A halo copy's
    value of that kind is wrong near the outer edge of the halo, where the
    copy's own neighbours are missing, so the model sends its owners' values
    to the copies (updateHalo) before it reads them. A decision every rank
    must take alike goes through anyRank.

    The solver hands the distribution to the model (setDistribution); without
    one (a serial run, a unit test) every call is a no-op on this rank alone.
\*---------------------------------------------------------------------------*/
#pragma once

#include "parallel/particleDistribution.H"

#include <vector>

namespace mps::parallel
{

class haloExchanges
{
public:
    void setDistribution(const particleDistribution* d) { distribution_ = d; }

protected:
    ~haloExchanges() = default;

    //- The owners' values of one array to their halo copies (collective)
    template <class T> void updateHalo(std::vector<T>& values) const
    {
        if (distribution_) distribution_->updateHalo(values);
    }

    //- Is x true on any rank (collective)?
    bool anyRank(bool x) const { return distribution_ ? distribution_->comm().any(x) : x; }

    //- The distribution handed over; null in a serial run
    const particleDistribution* distribution() const { return distribution_; }
    //- The ranks the particles are distributed over (this one alone without a distribution)
    communicator ranks() const { return distribution_ ? distribution_->comm() : communicator::self(); }

private:
    const particleDistribution* distribution_ = nullptr;
};

} // namespace mps::parallel
