#include "boundary/waveMaker/piston/piston.H"

#include "boundary/waveMaker/waveTheory/waveTheory.H"

namespace mps::waveMakers
{

namespace
{
const waveMaker::table::add<piston> registration("piston");
}

piston::piston(const dictionary& dict, const context& c) : waveMaker(dict, c)
{
    const regularWave wave = regularWave::read(dict, c.g, waveTheory::pistonTransfer);
    signal_ = wave.signal();
    motion_ = "piston (" + wave.text() + ")";
}

} // namespace mps::waveMakers
