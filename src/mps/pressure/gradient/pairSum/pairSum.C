#include "pressure/gradient/pairSum/pairSum.H"

namespace mps::pressureGradients
{

namespace
{
const pressureGradient::table::add<pairSum> registration("pairSum");
}

pairSum::pairSum(const dictionary&, const kernel::discretisation& disc) : pressureGradient(disc) {}

void pairSum::apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                    std::vector<vector>& result) const
{
    sumOverPairs(
        p, list,
        [&](std::size_t i)
        {
            const scalar phiI = phi[i];
            return [&phi, phiI](std::int32_t j) { return phiI + phi[j]; };
        },
        result);
}

} // namespace mps::pressureGradients
