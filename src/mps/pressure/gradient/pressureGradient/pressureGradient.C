#include "pressure/gradient/pressureGradient/pressureGradient.H"

namespace mps
{

std::unique_ptr<pressureGradient> pressureGradient::New(const dictionary& schemes, const kernel::discretisation& disc)
{
    return table::select(schemes, "gradient", "type", "minimumPressure", disc);
}

} // namespace mps
