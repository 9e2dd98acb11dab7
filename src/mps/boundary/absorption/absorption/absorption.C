#include "boundary/absorption/absorption/absorption.H"

namespace mps
{

std::unique_ptr<absorption> absorption::New(const dictionary& waveProperties)
{
    waveProperties.rejectRenamed("dampingZone", "the damping zone is an absorption model now; write 'absorption: "
                                                "{type: dampingZone, start: ..., end: ..., strength: ...}'");
    if (!waveProperties.found("absorption")) return nullptr;
    const dictionary d = waveProperties.subDict("absorption");
    auto model = table::New(d.get<std::string>("type"), d, "type", d);
    d.checkUnknownKeys();
    return model;
}

} // namespace mps
