#include "operators/laplacian/standard/standard.H"

namespace mps::laplacianModels
{

namespace
{
const laplacianModel::table::add<standard> registration("standard");
}

standard::standard(const dictionary&, const kernel::discretisation& disc)
    : radius_(disc.reLaplacian), coefficient_(2.0 * nDim / (disc.laplacian.lambda * disc.laplacian.n0))
{
}

} // namespace mps::laplacianModels
