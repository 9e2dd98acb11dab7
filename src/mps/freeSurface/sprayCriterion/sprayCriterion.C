#include "freeSurface/sprayCriterion/sprayCriterion.H"

namespace mps::freeSurface
{

namespace
{
const sprayCriterion::table::add<noModel> registration("none");
}

std::unique_ptr<sprayCriterion> sprayCriterion::New(const dictionary& dict, scalar l0)
{
    return table::New(dict.getOrDefault<std::string>("spray", "none"), dict, "spray", dict, l0);
}

} // namespace mps::freeSurface
