#include "parallel/domainDecomposition.H"

#include "io/dictionary.H"

#include <algorithm>
#include <limits>

namespace mps::parallel
{

decomposeParDict decomposeParDict::read(const std::filesystem::path& caseDir, int ranks)
{
    decomposeParDict d;
    const std::string file = "system/decomposeParDict";
    if (!std::filesystem::exists(caseDir / file))
    {
        throw inputError(file + ": not found; a parallel run (-parallel) needs it, with numberOfSubdomains "
                         + std::to_string(ranks) + " (the number of MPI ranks) and the method (rcb | multiJagged)");
    }
    const dictionary dict = dictionary::read(caseDir, file);
    d.numberOfSubdomains = dict.get<int>("numberOfSubdomains");
    if (d.numberOfSubdomains != ranks)
    {
        dict.fail("numberOfSubdomains", "keyword 'numberOfSubdomains': " + std::to_string(d.numberOfSubdomains)
                                            + " sub-domains, but the run has " + std::to_string(ranks)
                                            + " MPI ranks (mpirun -np " + std::to_string(d.numberOfSubdomains) + ")");
    }
    d.method = dict.getChoice("method", {"rcb", "multiJagged"}, "rcb");
    d.maxImbalance = dict.getOrDefault<double>("maxImbalance", 1.2);
    if (!(d.maxImbalance >= 1.0))
    {
        dict.fail("maxImbalance", "keyword 'maxImbalance': expected the ratio >= 1 of the largest rank's particles "
                                  "to the mean at which the particles are partitioned again");
    }
    dict.checkUnknownKeys();
    return d;
}

domainDecomposition::domainDecomposition(std::vector<box> boxes) : boxes_(std::move(boxes))
{
    constexpr scalar infinity = std::numeric_limits<scalar>::infinity();
    vector lower = vector::Constant(infinity), upper = vector::Constant(-infinity);
    for (const box& b : boxes_)
    {
        lower = lower.cwiseMin(b.lower);
        upper = upper.cwiseMax(b.upper);
    }
    for (box& b : boxes_)
    {
        for (int d = 0; d < nDim; ++d)
        {
            if (b.lower[d] == lower[d]) b.lower[d] = -infinity;
            if (b.upper[d] == upper[d]) b.upper[d] = infinity;
        }
    }
}

domainDecomposition::domainDecomposition()
    : domainDecomposition({box{vector::Constant(-std::numeric_limits<scalar>::infinity()),
                               vector::Constant(std::numeric_limits<scalar>::infinity())}})
{
}

int domainDecomposition::owner(const vector& x) const
{
    for (std::size_t r = 0; r < boxes_.size(); ++r)
        if (boxes_[r].contains(x)) return static_cast<int>(r);
    // Only a non-finite position is in no box (the boxes tile the plane): the nearest one
    // would be a guess, so the caller diagnoses it (checkParticles stops the run first).
    return -1;
}

void domainDecomposition::ranksNear(const vector& x, scalar distance, int except, std::vector<int>& ranks) const
{
    ranks.clear();
    const scalar d2 = distance * distance;
    for (std::size_t r = 0; r < boxes_.size(); ++r)
        if (static_cast<int>(r) != except && boxes_[r].squaredDistance(x) < d2) ranks.push_back(static_cast<int>(r));
}

} // namespace mps::parallel
