#include "boundary/waveMaker/piston/piston.H"

#include "boundary/waveMaker/waveTheory/waveTheory.H"

namespace mps::waveMakers
{

namespace
{
const waveMaker::table::add<piston> registration("piston");
}

piston::piston(const dictionary& dict, const context& c)
    : waveMaker(dict, c), wave_(regularWave::read(dict, c.g, waveTheory::pistonTransfer))
{
    signal_ = std::make_unique<regularSignal>(0.5 * wave_.stroke, wave_.period, wave_.rampTime);
}

} // namespace mps::waveMakers
