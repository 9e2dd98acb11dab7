#include "boundary/waveMaker/paddleFile/paddleFile.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mps
{

tableSignal::tableSignal(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw inputError(file.string() + ": cannot open the paddle motion file");
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo)
    {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue; // blank or comment only
        std::istringstream row(line);
        scalar t, x;
        std::string extra;
        if (!(row >> t >> x) || (row >> extra) || !std::isfinite(t) || !std::isfinite(x))
            throw inputError(file.string() + ":" + std::to_string(lineNo) + ": expected two numbers `t X` (time [s], "
                             + "paddle displacement [m]), found '" + line + "'");
        if (!t_.empty() && !(t > t_.back()))
            throw inputError(file.string() + ":" + std::to_string(lineNo) + ": time " + std::to_string(t)
                             + " does not increase (previous row: " + std::to_string(t_.back()) + ")");
        t_.push_back(t);
        x_.push_back(x);
    }
    if (t_.size() < 2) throw inputError(file.string() + ": expected at least two rows `t X`");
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
