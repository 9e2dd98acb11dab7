/*---------------------------------------------------------------------------*\
Class
    mps::pressureGradient

Description
    The pressure gradient of the correction step, the family of
    `gradient.type` in system/mpsSchemes. The forms of MPS are sums over the
    neighbours j of i within the gradient radius that carry a pressure
    (fluid and wall; not dummy):

        <grad p>_i = (D/n0) sum_{j != i} q_ij r_ij w_ij / |r_ij|^2

    (Koshizuka & Oka 1996, doi:10.13182/NSE96-A24205; paper eq. 2), with a
    pair term q_ij of the form's own (p_j - p_i for the plain gradient).
    sumOverPairs() is that loop; a form gives q_ij.

    Usage (system/mpsSchemes)
        gradient:
          type: minimumPressure   # a registered form (mpsOvertoppingFoam -listModels)
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/parallel.H"
#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace mps
{

class pressureGradient
{
public:
    static constexpr const char* familyName = "pressure gradient";
    //- Constructors by name: (the gradient dictionary, the radii and lattice constants)
    using table = runTimeSelectionTable<pressureGradient, const dictionary&, const kernel::discretisation&>;

    //- The form of the `gradient` entry of system/mpsSchemes (default minimumPressure)
    static std::unique_ptr<pressureGradient> New(const dictionary& schemes, const kernel::discretisation& disc);

    explicit pressureGradient(const kernel::discretisation& disc) : radius_(disc.reGradient), n0_(disc.gradient.n0) {}
    virtual ~pressureGradient() = default;

    //- <grad phi> of every particle that is not dummy (dummies: zero)
    virtual void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                       std::vector<vector>& result) const = 0;

    //- Radius of the gradient [m]: the list handed to apply() must reach it
    scalar radius() const { return radius_; }

    //- Written and tested for a run over several MPI ranks (doc/developerGuide.md)
    virtual bool distributed() const { return false; }

protected:
    //- (D/n0) sum_j q_ij r_ij w_ij / r_ij^2 over the non-dummy neighbours within the radius, into
    //  result; pairTerm(i) gives, once per particle, the callable q(j) of its pairs
    template <class PairTerm>
    void sumOverPairs(const particles& p, const neighbourList& list, PairTerm&& pairTerm,
                      std::vector<vector>& result) const
    {
        result.assign(p.size(), vector::Zero());
        const scalar factor = nDim / n0_;
        const scalar re = radius_;
        forEachParticle(p.size(),
                        [&](std::size_t i)
                        {
                            if (p.type[i] == particleType::dummy) return;
                            const auto q = pairTerm(i);
                            vector sum = vector::Zero();
                            for (const std::int32_t j : list.neighbours(i))
                            {
                                if (p.type[j] == particleType::dummy) continue;
                                const vector rij = p.position[j] - p.position[i];
                                const scalar r2 = rij.squaredNorm();
                                const scalar w = kernel::weight(std::sqrt(r2), re);
                                if (w > 0.0) sum += q(j) * w / r2 * rij;
                            }
                            result[i] = factor * sum;
                        });
    }

    scalar radius_;
    scalar n0_;
};

} // namespace mps
