/*---------------------------------------------------------------------------*\
Description
    OpenFOAM-style time directories of a case:

        <case>/<time>/particles.vtp     (a run on several ranks: particles.pvtp and a
                                        piece particles_<rank>.vtp a rank)
        <case>/<time>/uniform/time      (what a restart needs besides particles)
        <case>/<time>/uniform/functionObjects, uniform/waveMaker   (their state, when they have one)
        <case>/particles.pvd            (the time series, for ParaView)

    A time directory is written under a temporary name and renamed when
    complete, and particles.pvd is replaced by rename, so an interrupted run
    never leaves a half-written time behind.
\*---------------------------------------------------------------------------*/
#pragma once

#include "io/particleFile.H"
#include "parallel/communicator.H"

#include <filesystem>
#include <string>
#include <vector>

namespace mps
{

//- Name of a time directory: the time in general format with `precision`
//  significant digits, as OpenFOAM's timePrecision ("0.05", "1e-05")
std::string timeName(scalar t, int precision);

struct timeDirectory
{
    scalar value;
    std::string name;
    //- particles.vtp, or particles.pvtp for a time written by several ranks
    std::string particleFile = "particles.vtp";
};

//- Time directories of a case, sorted by time (names that are numbers only)
std::vector<timeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);

//- What uniform/time holds
struct timeState
{
    scalar value = 0.0;
    long index = 0;
    scalar deltaT = 0.0;
    //- Largest fluid acceleration of the step that ended here [m/s^2] (0: not known), for the
    //  acceleration limit of the next step
    scalar maxAcceleration = 0.0;
    //- History of the function objects (YAML, written to uniform/functionObjects when not empty)
    std::string functionObjects;
    //- The wave maker's state (YAML, written to uniform/waveMaker when not empty; read by the wave
    //  maker itself)
    std::string waveMaker;
};

//- Write <case>/<name>/ atomically. Over several ranks (comm parallel; collective) each writes the
//  first `owned` of its particles as its piece, and rank 0 the rest.
void writeTimeDirectory(const std::filesystem::path& caseDir, const std::string& name, const particles& p,
                        const particleFileInfo& info, const timeState& state,
                        const std::vector<std::string>* optionalFields = nullptr,
                        const parallel::communicator& comm = parallel::communicator::self(), std::size_t owned = 0);

//- Read uniform/time of a time directory (absent: zeros, except value from the name)
timeState readTimeState(const std::filesystem::path& caseDir, const timeDirectory& dir);

//- Rewrite <case>/particles.pvd (atomically) from the time directories present
void writeTimeSeries(const std::filesystem::path& caseDir);

//- Remove a time directory (purgeWrite)
void removeTimeDirectory(const std::filesystem::path& caseDir, const std::string& name);

} // namespace mps
