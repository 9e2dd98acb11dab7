/*---------------------------------------------------------------------------*\
Class
    mps::waveMakers::paddleFile

Description
    A piston that replays a laboratory paddle record: X(t) from a file of
    rows `t X` (time [s], displacement from the rest position [m]), linear
    between rows (tableSignal); `#` starts a comment. A bad row or a time
    that does not increase is an error naming file:line.

    Usage (constant/waveProperties)
        waveMaker:
          type: paddleFile
          paddle: paddle                    # wall region of system/particleDict
          file: constant/paddleMotion.dat   # relative to the case
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/waveMaker/piston/piston.H"
#include "io/columnFile.H"

#include <filesystem>
#include <vector>

namespace mps
{

//- Piecewise linear X(t) read from a file of `t X` rows
class tableSignal : public paddleSignal
{
public:
    //- Throws inputError naming file:line for a bad row or times that do not increase
    explicit tableSignal(const std::filesystem::path& file);
    scalar value(scalar t) const override;
    scalar rate(scalar t) const override;

private:
    twoColumns table_;
};

} // namespace mps

namespace mps::waveMakers
{

class paddleFile : public piston
{
public:
    paddleFile(const dictionary& dict, const context& c);
};

} // namespace mps::waveMakers
