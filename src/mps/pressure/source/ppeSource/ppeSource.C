#include "pressure/source/ppeSource/ppeSource.H"

#include <stdexcept>

namespace mps
{

std::unique_ptr<ppeSource> ppeSource::New(const dictionary& dict, const kernel::discretisation& disc)
{
    return table::New(dict.getOrDefault<std::string>("source", "numberDensity"), dict, "source", dict, disc);
}

void ppeSource::velocityDivergence(const particles&, const neighbourList&, const std::vector<vector>&,
                                   std::vector<scalar>&) const
{
    throw std::logic_error("ppeSource::velocityDivergence: this source sees no velocity");
}

} // namespace mps
