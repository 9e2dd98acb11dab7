#include "time/timeControl.H"

#include "io/dictionary.H"
#include "io/particleFile.H"

#include <algorithm>
#include <cmath>

namespace mps
{

timeControl timeControl::read(const std::filesystem::path& caseDir)
{
    return read(dictionary::read(caseDir, "system/controlDict"));
}

timeControl timeControl::read(const dictionary& d)
{
    timeControl c;
    d.getOrDefault<std::string>("application", "mpsOvertoppingFoam");
    const std::string startFrom = d.getChoice("startFrom", {"startTime", "latestTime"}, "startTime");
    c.startFrom = startFrom == "latestTime" ? startFromType::latestTime : startFromType::startTime;
    c.startTime = d.getOrDefault<double>("startTime", 0.0);
    const std::string stopAt = d.getChoice("stopAt", {"endTime", "writeNow", "noWriteNow"}, "endTime");
    c.stopAt = stopAt == "writeNow"     ? stopAtType::writeNow
               : stopAt == "noWriteNow" ? stopAtType::noWriteNow
                                        : stopAtType::endTime;
    c.endTime = d.get<double>("endTime");
    c.deltaT = d.get<double>("deltaT");
    const std::string wc =
        d.getChoice("writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "adjustableRunTime");
    c.writeControl = wc == "timeStep"  ? writeControlType::timeStep
                     : wc == "runTime" ? writeControlType::runTime
                                       : writeControlType::adjustableRunTime;
    c.writeInterval = d.get<double>("writeInterval");
    c.purgeWrite = d.getOrDefault<int>("purgeWrite", 0);
    c.timePrecision = d.getOrDefault<int>("timePrecision", 6);
    c.adjustTimeStep = d.getOrDefault<bool>("adjustTimeStep", false);
    c.maxCo = d.getOrDefault<double>("maxCo", 0.2);
    c.maxAccelerationNumber = d.getOrDefault<double>("maxAccelerationNumber", 0.5);
    c.maxDeltaT = d.getOrDefault<double>("maxDeltaT", c.deltaT > 0.0 ? 10.0 * c.deltaT : 1.0);
    c.runTimeModifiable = d.getOrDefault<bool>("runTimeModifiable", true);
    if (d.found("writeFields"))
    {
        // The restart fields may be listed too: they are written anyway. Which names are valid
        // depends on the models of the case: the solver checks them (mpsSolver::checkWriteFields).
        std::vector<std::string> optional;
        for (const std::string& name : d.getWords("writeFields"))
        {
            if (std::find(restartFields().begin(), restartFields().end(), name) == restartFields().end())
                optional.push_back(name);
        }
        c.writeFields = optional;
    }
    // Entries OpenFOAM users carry over that change nothing here.
    for (const char* ignored : {"writeFormat", "writePrecision", "writeCompression", "timeFormat"})
    {
        d.getOrDefault<std::string>(ignored, "");
    }
    d.subDictOrEmpty("functions");
    d.checkUnknownKeys();

    if (!(c.deltaT > 0.0)) d.fail("deltaT", "keyword 'deltaT': expected a positive time step [s]");
    if (!(c.endTime >= c.startTime)) d.fail("endTime", "keyword 'endTime': must not be before startTime");
    if (!(c.writeInterval > 0.0)) d.fail("writeInterval", "keyword 'writeInterval': expected a positive value");
    if (c.writeControl == writeControlType::timeStep && c.writeInterval != std::floor(c.writeInterval))
        d.fail("writeInterval", "keyword 'writeInterval': expected a whole number of steps for writeControl timeStep");
    if (c.purgeWrite < 0) d.fail("purgeWrite", "keyword 'purgeWrite': expected 0 or a positive count");
    if (c.timePrecision < 1 || c.timePrecision > 17)
        d.fail("timePrecision", "keyword 'timePrecision': expected 1 to 17 digits");
    if (!(c.maxCo > 0.0 && c.maxCo <= 1.0)) d.fail("maxCo", "keyword 'maxCo': expected a value in (0, 1]");
    if (!(c.maxAccelerationNumber > 0.0 && c.maxAccelerationNumber <= 1.0))
        d.fail("maxAccelerationNumber", "keyword 'maxAccelerationNumber': expected a value in (0, 1]");
    if (!(c.maxDeltaT > 0.0)) d.fail("maxDeltaT", "keyword 'maxDeltaT': expected a positive value [s]");
    return c;
}

bool timeControl::isWriteTime(scalar t, scalar dt, long index) const
{
    if (writeControl == writeControlType::timeStep)
    {
        return index % static_cast<long>(writeInterval) == 0;
    }
    // A write time k*writeInterval lies in (t - dt, t], with a tolerance for round-off.
    const scalar eps = 1e-9 * writeInterval;
    const long before = static_cast<long>(std::floor((t - dt + eps) / writeInterval));
    const long now = static_cast<long>(std::floor((t + eps) / writeInterval));
    return now > before;
}

timeControl::stepEnd timeControl::afterStep(scalar t, scalar dt, long index) const
{
    const bool writeNow = stopAt == stopAtType::writeNow;
    const bool noWriteNow = stopAt == stopAtType::noWriteNow;
    stepEnd end;
    end.stop = writeNow || noWriteNow || reachedEnd(t);
    end.write = !noWriteNow && (isWriteTime(t, dt, index) || reachedEnd(t) || writeNow);
    return end;
}

scalar timeControl::fitToWriteTime(scalar t, scalar dt) const
{
    scalar target = endTime;
    if (writeControl == writeControlType::adjustableRunTime)
    {
        const scalar eps = 1e-9 * writeInterval;
        const scalar nextWrite = (std::floor((t + eps) / writeInterval) + 1.0) * writeInterval;
        target = std::min(target, nextWrite);
    }
    const scalar remaining = target - t;
    if (remaining <= 0.0)
    {
        return dt;
    }
    // As OpenFOAM: reach the target in a whole number of equal steps no longer than dt.
    const scalar steps = std::ceil(remaining / dt - 1e-6);
    return steps <= 1.0 ? remaining : std::min(dt, remaining / steps);
}

} // namespace mps
