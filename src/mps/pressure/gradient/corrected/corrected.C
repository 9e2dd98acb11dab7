#include "pressure/gradient/corrected/corrected.H"

#include "io/dictionary.H"

#include "operators/operators.H"

namespace mps::pressureGradients
{

namespace
{
const pressureGradient::table::add<corrected> registration("corrected");
}

corrected::corrected(const dictionary& dict, const kernel::discretisation& disc)
    : pressureGradient(disc), conditionLimit_(dict.getOrDefault<double>("conditionLimit", 0.1))
{
    if (!(conditionLimit_ > 0.0 && conditionLimit_ < 1.0))
        dict.fail("conditionLimit", "keyword 'conditionLimit': expected a value in (0, 1)");
}

void corrected::apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                      std::vector<vector>& result) const
{
    result.assign(p.size(), vector::Zero());
    const scalar re = radius_;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy) return;
                        operators::tensor moment = operators::tensor::Zero();
                        vector sum = vector::Zero();
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.type[j] == particleType::dummy) continue;
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            const scalar w = kernel::weight(std::sqrt(r2), re);
                            if (w <= 0.0) continue;
                            moment.noalias() += (w / r2) * rij * rij.transpose();
                            sum += (phi[j] - phi[i]) * w / r2 * rij;
                        }
                        result[i] = operators::momentCorrected(moment, sum, n0_, conditionLimit_);
                    });
}

} // namespace mps::pressureGradients
