#include "regularisation/velocityFilter/velocityFilter.H"

namespace mps
{

namespace
{
const velocityFilter::table::add<noModel> registration("none");
}

std::unique_ptr<velocityFilter> velocityFilter::New(const dictionary& schemes, const kernel::discretisation& disc)
{
    return table::select(schemes, "velocityFilter", "type", "none", disc);
}

} // namespace mps
