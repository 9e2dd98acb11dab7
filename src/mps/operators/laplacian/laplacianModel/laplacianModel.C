#include "operators/laplacian/laplacianModel/laplacianModel.H"

namespace mps
{

std::unique_ptr<laplacianModel> laplacianModel::New(const dictionary& schemes, const kernel::discretisation& disc)
{
    return table::select(schemes, "laplacian", "type", "standard", disc);
}

} // namespace mps
