#include "pressure/gradient/pressureGradient/pressureGradient.H"

namespace mps
{

std::unique_ptr<pressureGradient> pressureGradient::New(const dictionary& schemes, const kernel::discretisation& disc)
{
    const dictionary dict = schemes.subDictOrEmpty("gradient");
    auto model = table::New(dict.getOrDefault<std::string>("type", "minimumPressure"), dict, "type", dict, disc);
    dict.checkUnknownKeys();
    return model;
}

} // namespace mps
