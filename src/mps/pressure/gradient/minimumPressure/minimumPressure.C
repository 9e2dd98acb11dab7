#include "pressure/gradient/minimumPressure/minimumPressure.H"

#include <algorithm>

namespace mps::pressureGradients
{

namespace
{
const pressureGradient::table::add<minimumPressure> registration("minimumPressure");
}

minimumPressure::minimumPressure(const dictionary&, const kernel::discretisation& disc) : pressureGradient(disc) {}

void minimumPressure::apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                            std::vector<vector>& result) const
{
    const scalar re2 = radius_ * radius_;
    sumOverPairs(
        p, list,
        [&](std::size_t i)
        {
            scalar phiHat = phi[i];
            for (const std::int32_t j : list.neighbours(i))
            {
                if (p.type[j] != particleType::dummy && (p.position[j] - p.position[i]).squaredNorm() < re2)
                    phiHat = std::min(phiHat, phi[j]);
            }
            return [&phi, phiHat](std::int32_t j) { return phi[j] - phiHat; };
        },
        result);
}

} // namespace mps::pressureGradients
