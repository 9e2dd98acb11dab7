#include "pressure/source/numberDensity/numberDensity.H"

namespace mps::ppeSources
{

namespace
{
const ppeSource::table::add<numberDensity> registration("numberDensity");
}

numberDensity::numberDensity(const dictionary& dict, const kernel::discretisation& disc)
    : ppeSource(disc), relaxation_(dict.getOrDefault<double>("relaxation", 0.2))
{
    if (!(relaxation_ > 0.0 && relaxation_ <= 1.0))
        dict.fail("relaxation", "keyword 'relaxation': expected a value in (0, 1]");
}

} // namespace mps::ppeSources
