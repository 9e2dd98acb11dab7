#include "pressure/source/higherOrder/higherOrder.H"

#include "operators/operators.H"

namespace mps::ppeSources
{

namespace
{
const ppeSource::table::add<higherOrder> registration("higherOrder");
}

higherOrder::higherOrder(const dictionary&, const kernel::discretisation& disc)
    : ppeSource(disc), numberDensityRadius_(disc.reNumberDensity)
{
}

void higherOrder::prepare(const particles& p, const neighbourList& list)
{
    operators::numberDensityRateDivergence(p, list, p.velocity, numberDensityRadius_, n0_, divergence_);
}

} // namespace mps::ppeSources
