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

namespace
{

//- The transpose of the corrected velocity gradient at particle i, M_i^-1 sum_j w_ij r_ij (u_j - u_i)^T / |r_ij|^2:
//  for a linear u, u_j - u_i = G r_ij, the sum is M_i G^T
tensor correctedGradientTransposeAt(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                                    scalar re, scalar n0, scalar conditionLimit, std::size_t i)
{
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
    return momentCorrected(moment, tensor(sum.transpose()), n0, conditionLimit);
}

} // namespace

void correctedDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                         scalar n0, scalar conditionLimit, std::vector<scalar>& result)
{
    result.assign(p.size(), 0.0);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy) return;
                        result[i] = correctedGradientTransposeAt(p, list, u, re, n0, conditionLimit, i).trace();
                    });
}

tensor correctedGradient(const particles& p, const neighbourList& list, const std::vector<vector>& u, scalar re,
                         scalar n0, scalar conditionLimit, std::size_t i)
{
    return correctedGradientTransposeAt(p, list, u, re, n0, conditionLimit, i).transpose();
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
