/*---------------------------------------------------------------------------*\
Class
    mps::parallel::domainDecomposition

Description
    Which rank owns which part of space: one box a rank, the boxes tiling the
    plane. A particle belongs to the rank whose box holds it (boxes are
    half-open, [min, max), so a point on a cut has one owner); the faces of
    the boxes on the outside of the decomposed region reach to infinity, so
    a particle that moves out of the region still has one.

    The boxes come from Zoltan2's geometric partitioning of the particles
    (zoltan2Partition, recursive coordinate bisection or multi-jagged); this
    class is the geometry alone, with no Trilinos type, so that the halo and
    the migration (particleDistribution) can be tested with boxes made by
    hand.

    Usage (system/decomposeParDict, as OpenFOAM's where the names fit)
        numberOfSubdomains: 2     # must be the number of MPI ranks
        method: rcb               # rcb | multiJagged (Zoltan2)
        maxImbalance: 1.2         # repartition when the largest rank holds this many
                                  # times the mean number of particles
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mps::parallel
{

//- An axis-aligned box [lower, upper) (bounds may be infinite)
struct box
{
    vector lower;
    vector upper;

    bool contains(const vector& x) const
    {
        for (int d = 0; d < nDim; ++d)
            if (!(x[d] >= lower[d] && x[d] < upper[d])) return false;
        return true;
    }
    //- Squared distance from x to the box (0 inside)
    scalar squaredDistance(const vector& x) const
    {
        scalar s = 0.0;
        for (int d = 0; d < nDim; ++d)
        {
            const scalar out = x[d] < lower[d] ? lower[d] - x[d] : (x[d] > upper[d] ? x[d] - upper[d] : 0.0);
            s += out * out;
        }
        return s;
    }
};

//- system/decomposeParDict
struct decomposeParDict
{
    int numberOfSubdomains = 1;
    std::string method = "rcb";
    scalar maxImbalance = 1.2;

    //- Read caseDir/system/decomposeParDict; numberOfSubdomains other than ranks is an input error
    static decomposeParDict read(const std::filesystem::path& caseDir, int ranks);
};

class domainDecomposition
{
public:
    //- One box a rank; boxes[r] is rank r's. Faces on the outside of the boxes' union are moved
    //  to infinity.
    explicit domainDecomposition(std::vector<box> boxes);
    //- One rank that owns everything
    domainDecomposition();

    int ranks() const { return static_cast<int>(boxes_.size()); }
    const box& boxOf(int rank) const { return boxes_[rank]; }

    //- The rank that owns a particle at x
    int owner(const vector& x) const;
    //- The ranks other than `except` whose box is closer to x than distance (ascending)
    void ranksNear(const vector& x, scalar distance, int except, std::vector<int>& ranks) const;

private:
    std::vector<box> boxes_;
};

} // namespace mps::parallel
