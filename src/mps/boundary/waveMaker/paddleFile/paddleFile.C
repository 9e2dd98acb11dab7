#include "boundary/waveMaker/paddleFile/paddleFile.H"

#include "io/columnFile.H"
#include "io/dictionary.H"

namespace mps
{

tableSignal::tableSignal(const std::filesystem::path& file)
    : table_(readTwoColumns(file, "paddle motion", "`t X` (time [s], paddle displacement [m])", "time"))
{
}

scalar tableSignal::value(scalar t) const
{
    if (t <= table_.first.front()) return table_.second.front();
    if (t >= table_.first.back()) return table_.second.back();
    return table_.interpolate(t);
}

scalar tableSignal::rate(scalar time) const
{
    const std::vector<scalar>& t = table_.first;
    const std::vector<scalar>& x = table_.second;
    if (time < t.front() || time >= t.back()) return 0.0;
    const std::size_t i = table_.segment(time);
    return (x[i + 1] - x[i]) / (t[i + 1] - t[i]);
}

} // namespace mps

namespace mps::waveMakers
{

namespace
{
const waveMaker::table::add<paddleFile> registration("paddleFile");
}

paddleFile::paddleFile(const dictionary& dict, const context& c) : piston(dict, c, signalOnly{})
{
    const std::string file = dict.get<std::string>("file");
    signal_ = std::make_unique<tableSignal>(c.caseDir / file);
    motion_ = "paddleFile (" + file + ")";
}

} // namespace mps::waveMakers
