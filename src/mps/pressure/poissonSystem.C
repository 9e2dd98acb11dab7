#include "pressure/poissonSystem.H"

#include "core/parallel.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/laplacianModel/laplacianModel.H"
#include "parallel/particleDistribution.H"
#include "pressure/source/ppeSource/ppeSource.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mps::pressure
{

std::size_t poissonSystem::unknowns() const
{
    return static_cast<std::size_t>(std::count(dirichlet.begin(), dirichlet.end(), 0));
}

namespace
{

//- Union-find over particle indices
struct disjointSets
{
    std::vector<std::int32_t> parent;
    explicit disjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    std::int32_t find(std::int32_t i)
    {
        while (parent[i] != i)
        {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    }
    void join(std::int32_t a, std::int32_t b)
    {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

} // namespace

namespace
{

class vectorEntries : public entryStorage
{
public:
    void allocate(std::size_t entries) override
    {
        columns_.resize(entries);
        values_.resize(entries);
    }
    std::int32_t* columns() override { return columns_.data(); }
    scalar* values() override { return values_.data(); }

private:
    std::vector<std::int32_t> columns_;
    std::vector<scalar> values_;
};

} // namespace

namespace
{

//- What the ranks agree on for each cluster: its smallest global row (its name), whether it touches
//  a Dirichlet particle, and its reference candidate (least number density, lowest id)
struct clusterKeys
{
    std::vector<std::int64_t> label;
    std::vector<std::uint8_t> grounded;
    std::vector<scalar> referenceDensity;
    std::vector<std::int64_t> referenceId;
};

//- Spread the keys over the clusters that cross ranks: each rank combines them over its part of a
//  cluster (the local trees of `clusters`, halo copies included) and the owners' values go to the
//  copies, until no rank's values change. Every coupled pair with one end owned is on the rank that
//  owns it (the halo holds all particles within the Laplacian's radius of the rank's box), so the
//  result is the clusters over all ranks.
void spreadOverRanks(clusterKeys& keys, disjointSets& clusters, const std::vector<std::uint8_t>& member,
                     std::size_t owned, const parallel::particleDistribution& distribution)
{
    const std::size_t n = member.size();
    clusterKeys rootKeys = keys;
    for (int round = 0;; ++round)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!member[i]) continue;
            // The root's own key too: a halo copy's may have come from its owner since
            const auto root = static_cast<std::size_t>(clusters.find(static_cast<std::int32_t>(i)));
            rootKeys.label[root] = std::min(rootKeys.label[root], keys.label[i]);
            rootKeys.grounded[root] |= keys.grounded[i];
            if (keys.referenceDensity[i] < rootKeys.referenceDensity[root]
                || (keys.referenceDensity[i] == rootKeys.referenceDensity[root]
                    && keys.referenceId[i] < rootKeys.referenceId[root]))
            {
                rootKeys.referenceDensity[root] = keys.referenceDensity[i];
                rootKeys.referenceId[root] = keys.referenceId[i];
            }
        }
        bool changed = false;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!member[i]) continue;
            const auto root = static_cast<std::size_t>(clusters.find(static_cast<std::int32_t>(i)));
            changed |= i < owned
                       && (keys.label[i] != rootKeys.label[root] || keys.grounded[i] != rootKeys.grounded[root]
                           || keys.referenceId[i] != rootKeys.referenceId[root]);
            keys.label[i] = rootKeys.label[root];
            keys.grounded[i] = rootKeys.grounded[root];
            keys.referenceDensity[i] = rootKeys.referenceDensity[root];
            keys.referenceId[i] = rootKeys.referenceId[root];
        }
        if (!distribution.comm().any(changed)) return;
        distribution.updateHalo(keys.label);
        distribution.updateHalo(keys.grounded);
        distribution.updateHalo(keys.referenceDensity);
        distribution.updateHalo(keys.referenceId);
        if (round > distribution.comm().size() * 4 + 64)
            throw std::logic_error("poissonSystem: the clusters over the ranks did not settle");
    }
}

} // namespace

poissonSystem assemble(const particles& p, const neighbourList& list, const laplacianModel& laplacian,
                       const ppeSource& source, scalar compressibility, scalar rho, scalar dt,
                       std::shared_ptr<entryStorage> storage, const parallel::particleDistribution* distribution)
{
    const std::size_t n = p.size();
    const bool distributed = distribution && distribution->comm().parallel();
    // The particles whose rows have equations: this rank's
    const std::size_t owned = distributed ? distribution->owned() : n;
    const scalar re = laplacian.radius();
    const scalar re2 = re * re;
    auto isDirichletCandidate = [&](std::size_t i) { return p.freeSurface[i] != 0; };
    auto carriesPressure = [&](std::size_t i) { return p.type[i] != particleType::dummy; };
    // One test for "j enters row i" in every pass, so that counting and filling agree.
    auto couples = [&](std::size_t i, std::size_t j)
    {
        const scalar r2 = (p.position[j] - p.position[i]).squaredNorm();
        return carriesPressure(j) && r2 > 0.0 && r2 < re2;
    };

    // 1. Clusters of unknowns, and whether each touches a Dirichlet particle.
    std::vector<std::uint8_t> dirichlet(n, 0);
    for (std::size_t i = 0; i < n; ++i) dirichlet[i] = carriesPressure(i) && isDirichletCandidate(i);
    disjointSets clusters(n);
    std::vector<std::uint8_t> touchesDirichlet(n, 0);
    // Union-find: each unknown pair is joined once (j > i), and the distance test of a Dirichlet
    // neighbour stops at the first one that couples. Threads join the pairs within their block of
    // particles (a block's trees stay inside it: a root is the smallest index of its tree), and
    // the few pairs across blocks are joined after; the clusters, and their roots, are the same
    // for any thread count.
    const blockRanges ranges = threadBlocks(n);
    std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> crossing(ranges.blocks);
    forEachBlock(ranges,
                 [&](std::size_t b, std::size_t begin, std::size_t end)
                 {
                     std::vector<std::pair<std::int32_t, std::int32_t>> across;
                     for (std::size_t i = begin; i < end; ++i)
                     {
                         if (!carriesPressure(i) || dirichlet[i]) continue;
                         for (const std::int32_t j : list.neighbours(i))
                         {
                             if (dirichlet[j])
                             {
                                 if (!touchesDirichlet[i] && couples(i, j)) touchesDirichlet[i] = 1;
                             }
                             else if (static_cast<std::size_t>(j) > i && couples(i, j))
                             {
                                 if (static_cast<std::size_t>(j) < end)
                                     clusters.join(static_cast<std::int32_t>(i), j);
                                 else
                                     across.emplace_back(static_cast<std::int32_t>(i), j);
                             }
                         }
                     }
                     crossing[b] = std::move(across);
                 });
    for (const auto& pairs : crossing)
        for (const auto& [i, j] : pairs) clusters.join(i, j);
    poissonSystem system;
    if (!distributed)
    {
        std::vector<std::uint8_t> clusterGrounded(n, 0);
        std::vector<std::int32_t> reference(n, -1);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!carriesPressure(i) || dirichlet[i]) continue;
            const std::int32_t root = clusters.find(static_cast<std::int32_t>(i));
            clusterGrounded[root] |= touchesDirichlet[i];
            std::int32_t& r = reference[root];
            if (r < 0 || p.numberDensity[i] < p.numberDensity[r]
                || (p.numberDensity[i] == p.numberDensity[r] && p.id[i] < p.id[r]))
            {
                r = static_cast<std::int32_t>(i);
            }
        }
        for (std::size_t root = 0; root < n; ++root)
        {
            if (reference[root] >= 0 && !clusterGrounded[root])
            {
                dirichlet[reference[root]] = 1;
                ++system.referencedClusters;
            }
        }
    }
    else
    {
        // Named by the particles' ids until the rows are numbered: a cluster's label only has to
        // be the same on every rank.
        std::vector<std::uint8_t> unknown(n, 0);
        clusterKeys keys;
        keys.label.assign(p.id.begin(), p.id.end());
        keys.grounded = touchesDirichlet;
        keys.referenceDensity.assign(p.numberDensity.begin(), p.numberDensity.end());
        keys.referenceId.assign(p.id.begin(), p.id.end());
        for (std::size_t i = 0; i < n; ++i) unknown[i] = carriesPressure(i) && !dirichlet[i];
        spreadOverRanks(keys, clusters, unknown, owned, *distribution);
        std::int64_t references = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (unknown[i] && !keys.grounded[i] && keys.referenceId[i] == p.id[i])
            {
                dirichlet[i] = 1;
                references += i < owned;
            }
        }
        system.referencedClusters = static_cast<std::size_t>(distribution->comm().sum(references));
    }

    // 2. One row per pressure-carrying particle, in particle order (particles are cell-ordered,
    //    so rows are local).
    system.rowOf.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!carriesPressure(i)) continue;
        system.rowOf[i] = static_cast<std::int32_t>(system.particleOf.size());
        system.particleOf.push_back(static_cast<std::int32_t>(i));
        system.rowIds.push_back(p.id[i]);
        system.dirichlet.push_back(dirichlet[i]);
    }
    const std::size_t rows = system.particleOf.size();
    // Rows of this rank's particles first (particle order: the halo copies come after them)
    const std::size_t m = static_cast<std::size_t>(
        std::lower_bound(system.particleOf.begin(), system.particleOf.end(), static_cast<std::int32_t>(owned))
        - system.particleOf.begin());
    system.ownedRows = m;
    system.distributed = distributed;
    if (distributed)
    {
        const std::int64_t first = distribution->comm().exclusiveSum(static_cast<std::int64_t>(m));
        std::vector<std::int64_t> globalRowOf(n, -1);
        for (std::size_t r = 0; r < m; ++r) globalRowOf[system.particleOf[r]] = first + static_cast<std::int64_t>(r);
        distribution->updateHalo(globalRowOf);
        system.globalRow.resize(rows);
        for (std::size_t r = 0; r < rows; ++r) system.globalRow[r] = globalRowOf[system.particleOf[r]];
    }
    auto isUnknown = [&](std::int32_t j) { return system.rowOf[j] >= 0 && !dirichlet[j]; };

    // 3. Row lengths, then fill: diagonal plus one entry per unknown neighbour.
    std::vector<std::int64_t> length(m + 1, 0);
    forEachParticle(m,
                    [&](std::size_t row)
                    {
                        const std::size_t i = system.particleOf[row];
                        std::int64_t count = 1;
                        if (!dirichlet[i])
                        {
                            for (const std::int32_t j : list.neighbours(i)) count += isUnknown(j) && couples(i, j);
                        }
                        length[row + 1] = count;
                    });
    system.rowOffsets.resize(m + 1);
    std::partial_sum(length.begin(), length.end(), system.rowOffsets.begin());
    const std::size_t entries = static_cast<std::size_t>(system.rowOffsets[m]);
    system.storage = storage ? std::move(storage) : std::make_shared<vectorEntries>();
    system.storage->allocate(entries);
    system.columns = {system.storage->columns(), entries};
    system.values = {system.storage->values(), entries};
    system.rhs.resize(m);

    const scalar compressibilityTerm = compressibility * rho / (dt * dt);
    forEachParticle(m,
                    [&](std::size_t row)
                    {
                        const std::size_t i = system.particleOf[row];
                        const std::int64_t begin = system.rowOffsets[row];
                        std::int64_t k = begin + 1;
                        scalar diagonal = compressibilityTerm;
                        // a_ij of every neighbour, in list order, from the Laplacian model
                        const auto neighbours = list.neighbours(i);
                        thread_local std::vector<scalar> pairCoefficient;
                        pairCoefficient.resize(neighbours.size());
                        laplacian.pairCoefficients(p, neighbours, i, pairCoefficient.data());
                        for (std::size_t e = 0; e < neighbours.size(); ++e)
                        {
                            const std::int32_t j = neighbours[e];
                            const scalar a = pairCoefficient[e];
                            // A non-zero coefficient is a coupled pair; a zero one is tested, so that
                            // the entries are those the row lengths counted.
                            if (a == 0.0 && !couples(i, j)) continue;
                            diagonal += a;
                            if (!dirichlet[i] && isUnknown(j))
                            {
                                system.columns[k] = system.rowOf[j];
                                system.values[k] = -a;
                                ++k;
                            }
                        }
                        // A Dirichlet row d_i p_i = 0 keeps the diagonal it would have, so that every
                        // row has the same scale (an isolated particle without compressibility: 1).
                        if (dirichlet[i] && !(diagonal > 0.0)) diagonal = 1.0;
                        system.columns[begin] = static_cast<std::int32_t>(row);
                        system.values[begin] = diagonal;
                        // Sort the row by column (Tpetra's local constructor wants sorted rows), in
                        // place: rows are a few dozen entries, and most arrive nearly sorted.
                        const std::int64_t end = system.rowOffsets[row + 1];
                        for (std::int64_t e = begin + 1; e < end; ++e)
                        {
                            const std::int32_t column = system.columns[e];
                            const scalar value = system.values[e];
                            std::int64_t f = e;
                            for (; f > begin && system.columns[f - 1] > column; --f)
                            {
                                system.columns[f] = system.columns[f - 1];
                                system.values[f] = system.values[f - 1];
                            }
                            system.columns[f] = column;
                            system.values[f] = value;
                        }
                        system.rhs[row] = dirichlet[i] ? 0.0 : source.value(p, i, rho, dt);
                    });
    return system;
}

} // namespace mps::pressure
