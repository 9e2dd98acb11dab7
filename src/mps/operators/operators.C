#include "operators/operators.H"

#include "core/parallel.H"

#include <algorithm>
#include <cmath>

namespace mps::operators
{

using kernel::weight;

void numberDensity(const particles& p, const neighbourList& list, scalar re, std::vector<scalar>& n)
{
    n.resize(p.size());
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        scalar sum = 0.0;
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            sum += weight((p.position[j] - p.position[i]).norm(), re);
                        }
                        n[i] = sum;
                    });
}

void divergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re, scalar n0,
                std::vector<scalar>& result)
{
    result.assign(p.size(), 0.0);
    const scalar factor = nDim / n0;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy) return;
                        scalar sum = 0.0;
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.type[j] == particleType::dummy) continue;
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            const scalar w = weight(std::sqrt(r2), re);
                            if (w > 0.0) sum += (u[j] - u[i]).dot(rij) * w / r2;
                        }
                        result[i] = factor * sum;
                    });
}

void correctedDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                         scalar n0, scalar conditionLimit, std::vector<scalar>& result)
{
    result.assign(p.size(), 0.0);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy) return;
                        tensor moment = tensor::Zero(), sum = tensor::Zero();
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.type[j] == particleType::dummy) continue;
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            const scalar w = weight(std::sqrt(r2), re);
                            if (w <= 0.0) continue;
                            moment.noalias() += (w / r2) * rij * rij.transpose();
                            sum.noalias() += (w / r2) * (u[j] - u[i]) * rij.transpose();
                        }
                        // grad u = sum M^-1, and M is symmetric: div u = trace(M^-1 sum^T)
                        result[i] = momentCorrected(moment, tensor(sum.transpose()), n0, conditionLimit).trace();
                    });
}

void numberDensityRateDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                                 scalar n0, std::vector<scalar>& result)
{
    result.assign(p.size(), 0.0);
    const scalar re2 = re * re;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy) return;
                        // Every neighbour counts, dummies too: this is the rate of change of the
                        // number density n_i, whose error the PPE source corrects.
                        scalar sum = 0.0;
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            if (r2 > 0.0 && r2 < re2) sum += re * (u[j] - u[i]).dot(rij) / (r2 * std::sqrt(r2));
                        }
                        result[i] = sum / n0;
                    });
}

} // namespace mps::operators
