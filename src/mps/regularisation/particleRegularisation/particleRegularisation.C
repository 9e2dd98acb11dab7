#include "regularisation/particleRegularisation/particleRegularisation.H"

namespace mps
{

namespace
{
const particleRegularisation::table::add<noModel> registration("none");
}

std::unique_ptr<particleRegularisation> particleRegularisation::New(const dictionary& schemes, scalar l0)
{
    if (schemes.found("collision"))
        schemes.fail("collision", "keyword 'collision': the collision model is a particle regularisation now; write "
                                  "'regularisation: {type: collision, distance: ..., restitution: ...}' (type: none "
                                  "switches it off)");
    const dictionary dict = schemes.subDictOrEmpty("regularisation");
    auto model = table::New(dict.getOrDefault<std::string>("type", "collision"), dict, "type", dict, l0);
    // Switched off, the model's entries stay in the file for when it is switched on again.
    if (!model) dict.allowAll();
    dict.checkUnknownKeys();
    return model;
}

} // namespace mps
