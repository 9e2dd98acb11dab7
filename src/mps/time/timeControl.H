/*---------------------------------------------------------------------------*\
Class
    mps::timeControl

Description
    The time-control entries of system/controlDict, with OpenFOAM's names and
    meanings:

    Usage
        application:    mpsOvertoppingFoam
        startFrom:      startTime     # startTime | latestTime
        startTime:      0
        stopAt:         endTime       # endTime | writeNow | noWriteNow
        endTime:        1.0
        deltaT:         1e-4
        writeControl:   adjustableRunTime   # timeStep | runTime | adjustableRunTime
        writeInterval:  0.05          # [s], or [steps] for timeStep
        purgeWrite:     0             # keep only the newest N times (0: keep all)
        timePrecision:  6             # significant digits of time names
        adjustTimeStep: true
        maxCo:          0.2           # |u| dt / l0
        maxAccelerationNumber: 0.5    # dt sqrt(|a| / l0), a of the last step
        maxDeltaT:      1e-3
        runTimeModifiable: true       # re-read this file when it changes
        writeFields: [freeSurface, spray]   # optional fields to write (default: all in use)

    Write times are multiples of writeInterval counted from time 0, so a run
    restarted from any written time writes at the same times as an
    uninterrupted one.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mps
{

class dictionary;

struct timeControl
{
    enum class startFromType
    {
        startTime,
        latestTime
    };
    enum class stopAtType
    {
        endTime,
        writeNow,
        noWriteNow
    };
    enum class writeControlType
    {
        timeStep,
        runTime,
        adjustableRunTime
    };

    startFromType startFrom = startFromType::startTime;
    scalar startTime = 0.0;
    stopAtType stopAt = stopAtType::endTime;
    scalar endTime = 0.0;
    scalar deltaT = 0.0;
    writeControlType writeControl = writeControlType::adjustableRunTime;
    scalar writeInterval = 0.0;
    int purgeWrite = 0;
    int timePrecision = 6;
    bool adjustTimeStep = false;
    scalar maxCo = 0.2;
    //- dt <= maxAccelerationNumber sqrt(l0 / |a|max): a particle's velocity change in one step
    //  moves it by at most a fraction of l0, however it was accelerated (pressure spikes, impacts).
    //  The pressure part of a is about l0 eps / dt^2 (eps: the number-density error of the step),
    //  so the limit binds when eps exceeds maxAccelerationNumber^2: 25 % at the default.
    scalar maxAccelerationNumber = 0.5;
    scalar maxDeltaT = 1.0;
    bool runTimeModifiable = true;
    //- Optional point-data fields to write (numberDensity, freeSurface, the written fields of the
    //  models in use); the restart fields are always written. Not given: every optional field
    //  the case computes.
    std::optional<std::vector<std::string>> writeFields;

    //- Read system/controlDict of caseDir
    static timeControl read(const std::filesystem::path& caseDir);
    static timeControl read(const dictionary& controlDict);

    //- Is a step that ends at time t (index = step count) a write time?
    bool isWriteTime(scalar t, scalar dt, long index) const;

    //- Shorten dt so that the step lands on the next write time or endTime
    scalar fitToWriteTime(scalar t, scalar dt) const;

    //- Has the run reached endTime at time t (to a round-off of deltaT)?
    bool reachedEnd(scalar t) const { return t >= endTime - 1e-9 * deltaT; }

    //- What a step that ends at time t (index = step count) is followed by: a written time
    //  (a write time, endTime, or stopAt writeNow) and the end of the run (endTime, or stopAt
    //  writeNow or noWriteNow; noWriteNow writes nothing)
    struct stepEnd
    {
        bool write = false;
        bool stop = false;
    };
    stepEnd afterStep(scalar t, scalar dt, long index) const;
};

} // namespace mps
