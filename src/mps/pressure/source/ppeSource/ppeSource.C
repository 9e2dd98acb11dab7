#include "pressure/source/ppeSource/ppeSource.H"

namespace mps
{

std::unique_ptr<ppeSource> ppeSource::New(const dictionary& dict, const kernel::discretisation& disc)
{
    return table::New(dict.getOrDefault<std::string>("source", "numberDensity"), dict, "source", dict, disc);
}

} // namespace mps
