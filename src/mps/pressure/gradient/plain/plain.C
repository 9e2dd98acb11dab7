#include "pressure/gradient/plain/plain.H"

namespace mps::pressureGradients
{

namespace
{
const pressureGradient::table::add<plain> registration("plain");
}

plain::plain(const dictionary&, const kernel::discretisation& disc) : pressureGradient(disc) {}

void plain::apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                  std::vector<vector>& result) const
{
    sumOverPairs(
        p, list,
        [&](std::size_t i)
        {
            const scalar phiI = phi[i];
            return [&phi, phiI](std::int32_t j) { return phi[j] - phiI; };
        },
        result);
}

} // namespace mps::pressureGradients
