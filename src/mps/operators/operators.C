#include "operators/operators.H"

#include "core/parallel.H"

#include <algorithm>
#include <cmath>

#include <type_traits>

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

void gradient(const particles& p, const neighbourList& list, const std::vector<scalar>& phi, scalar re, scalar n0,
              gradientForm form, std::vector<vector>& result)
{
    result.assign(p.size(), vector::Zero());
    const scalar factor = nDim / n0;
    const scalar re2 = re * re;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy)
                        {
                            return;
                        }
                        // phi_hat: phi_i itself (plain) or the minimum over i and its neighbours within re
                        scalar phiHat = phi[i];
                        if (form == gradientForm::minimumPressure)
                        {
                            for (const std::int32_t j : list.neighbours(i))
                            {
                                if (p.type[j] != particleType::dummy
                                    && (p.position[j] - p.position[i]).squaredNorm() < re2)
                                {
                                    phiHat = std::min(phiHat, phi[j]);
                                }
                            }
                        }
                        vector sum = vector::Zero();
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.type[j] == particleType::dummy)
                            {
                                continue;
                            }
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            const scalar w = weight(std::sqrt(r2), re);
                            if (w > 0.0)
                            {
                                const scalar difference = phi[j] - phiHat;
                                sum += difference * w / r2 * rij;
                            }
                        }
                        result[i] = factor * sum;
                    });
}

template <class Value>
void laplacian(const particles& p, const neighbourList& list, const std::vector<Value>& phi, scalar re,
               const kernel::latticeConstants& lattice, std::vector<Value>& result)
{
    Value zero;
    if constexpr (std::is_same_v<Value, scalar>)
        zero = 0.0;
    else
        zero = Value::Zero();
    result.assign(p.size(), zero);
    const scalar factor = 2.0 * nDim / (lattice.lambda * lattice.n0);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy)
                        {
                            return;
                        }
                        Value sum = zero;
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.type[j] != particleType::dummy)
                            {
                                sum += (phi[j] - phi[i]) * weight((p.position[j] - p.position[i]).norm(), re);
                            }
                        }
                        result[i] = factor * sum;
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

template void laplacian<scalar>(const particles&, const neighbourList&, const std::vector<scalar>&, scalar,
                                const kernel::latticeConstants&, std::vector<scalar>&);
template void laplacian<vector>(const particles&, const neighbourList&, const std::vector<vector>&, scalar,
                                const kernel::latticeConstants&, std::vector<vector>&);

} // namespace mps::operators
