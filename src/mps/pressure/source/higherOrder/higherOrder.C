#include "pressure/source/higherOrder/higherOrder.H"

#include "operators/operators.H"

namespace mps::ppeSources
{

namespace
{
const ppeSource::table::add<higherOrder> registration(
    "higherOrder", "in the wave flume the waves decay faster than with the default (doc/waves.md); not over MPI ranks");
}

higherOrder::higherOrder(const dictionary&, const kernel::discretisation& disc)
    : ppeSource(disc), numberDensityRadius_(disc.reNumberDensity)
{
}

void higherOrder::prepare(const particles& p, const neighbourList& list)
{
    velocityDivergence(p, list, p.velocity, divergence_);
}

void higherOrder::velocityDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                                     std::vector<scalar>& result) const
{
    operators::numberDensityRateDivergence(p, list, u, numberDensityRadius_, n0_, result);
}

} // namespace mps::ppeSources
