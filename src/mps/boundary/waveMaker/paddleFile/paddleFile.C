#include "boundary/waveMaker/paddleFile/paddleFile.H"

#include "io/columnFile.H"
#include "io/dictionary.H"

#include <algorithm>

namespace mps
{

tableSignal::tableSignal(const std::filesystem::path& file)
{
    twoColumns table = readTwoColumns(file, "paddle motion", "`t X` (time [s], paddle displacement [m])", "time");
    t_ = std::move(table.first);
    x_ = std::move(table.second);
}

scalar tableSignal::value(scalar t) const
{
    if (t <= t_.front()) return x_.front();
    if (t >= t_.back()) return x_.back();
    const std::size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;
    const scalar s = (t - t_[i]) / (t_[i + 1] - t_[i]);
    return (1.0 - s) * x_[i] + s * x_[i + 1];
}

scalar tableSignal::rate(scalar t) const
{
    if (t < t_.front() || t >= t_.back()) return 0.0;
    const std::size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;
    return (x_[i + 1] - x_[i]) / (t_[i + 1] - t_[i]);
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
