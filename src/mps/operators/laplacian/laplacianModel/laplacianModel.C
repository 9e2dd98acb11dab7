#include "operators/laplacian/laplacianModel/laplacianModel.H"

namespace mps
{

std::unique_ptr<laplacianModel> laplacianModel::New(const dictionary& schemes, const kernel::discretisation& disc)
{
    const dictionary dict = schemes.subDictOrEmpty("laplacian");
    auto model = table::New(dict.getOrDefault<std::string>("type", "standard"), dict, "type", dict, disc);
    dict.checkUnknownKeys();
    return model;
}

} // namespace mps
