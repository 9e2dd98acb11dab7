#include "regularisation/particleRegularisation/particleRegularisation.H"

namespace mps
{

namespace
{
const particleRegularisation::table::add<noModel> registration("none");
}

std::unique_ptr<particleRegularisation> particleRegularisation::New(const dictionary& schemes, scalar l0)
{
    schemes.rejectRenamed("collision", "the collision model is a particle regularisation now; write "
                                       "'regularisation: {type: collision, distance: ..., restitution: ...}' (type: "
                                       "none switches it off)");
    return table::select(schemes, "regularisation", "type", "collision", l0);
}

} // namespace mps
