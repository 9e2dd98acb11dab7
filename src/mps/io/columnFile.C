#include "io/columnFile.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mps
{

std::size_t twoColumns::segment(scalar x) const
{
    const std::size_t above = std::upper_bound(first.begin(), first.end(), x) - first.begin();
    return std::min(above, first.size() - 1) - 1;
}

scalar twoColumns::interpolate(scalar x) const
{
    const std::size_t i = segment(x);
    const scalar s = (x - first[i]) / (first[i + 1] - first[i]);
    return (1.0 - s) * second[i] + s * second[i + 1];
}

twoColumns readTwoColumns(const std::filesystem::path& file, const std::string& what, const std::string& row,
                          const std::string& firstName)
{
    std::ifstream in(file);
    if (!in) throw inputError(file.string() + ": cannot open the " + what + " file");
    twoColumns table;
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo)
    {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue; // blank or comment only
        std::istringstream values(line);
        scalar a, b;
        std::string extra;
        if (!(values >> a >> b) || (values >> extra) || !std::isfinite(a) || !std::isfinite(b))
            throw inputError(file.string() + ":" + std::to_string(lineNo) + ": expected two numbers " + row
                             + ", found '" + line + "'");
        if (!table.first.empty() && !(a > table.first.back()))
            throw inputError(file.string() + ":" + std::to_string(lineNo) + ": " + firstName + " " + std::to_string(a)
                             + " does not increase (previous row: " + std::to_string(table.first.back()) + ")");
        table.first.push_back(a);
        table.second.push_back(b);
    }
    if (table.first.size() < 2) throw inputError(file.string() + ": expected at least two rows " + row);
    return table;
}

} // namespace mps
