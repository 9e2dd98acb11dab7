/*---------------------------------------------------------------------------*\
Description
    A data file of two columns of numbers, one row a line, `#` starting a
    comment (a paddle motion, a wave spectrum, a surface-elevation record):
    read with an error naming file:line for a bad row, and the first column
    checked to increase.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <filesystem>
#include <string>
#include <vector>

namespace mps
{

struct twoColumns
{
    std::vector<scalar> first, second;

    //- The row i such that first[i] <= x < first[i + 1] (the last segment at x = first.back());
    //  for x within [first.front(), first.back()]
    std::size_t segment(scalar x) const;

    //- second, linear in first between rows; for x within [first.front(), first.back()]
    scalar interpolate(scalar x) const;
};

//- The rows of file; what names the file in a message ("paddle motion"), row the row as the
//  message spells it ("`t X` (time [s], paddle displacement [m])"), firstName the first column's
//  name ("time"). inputError for a missing file, a row that is not two finite numbers, a first
//  column that does not increase, or fewer than two rows.
twoColumns readTwoColumns(const std::filesystem::path& file, const std::string& what, const std::string& row,
                          const std::string& firstName);

} // namespace mps
