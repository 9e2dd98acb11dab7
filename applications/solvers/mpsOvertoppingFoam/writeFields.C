#include "mpsSolver.H"

#include <iostream>

using namespace mps;

void mpsSolver::writeFields()
{
    phaseTimers::scope timer(timers_, phaseTimers::output);
    markOutputLayers();
    const std::string name = timeName(time_, control_.timePrecision);
    info_.time = time_;
    writeTimeDirectory(caseDir_, name, particles_, info_,
                       {time_, index_, unfittedDeltaT_, maxAcceleration_, functionObjectState()});
    if (writtenTimes_.empty() || writtenTimes_.back() != name) writtenTimes_.push_back(name);
    // purgeWrite keeps the newest N times written by this run, as OpenFOAM.
    while (control_.purgeWrite > 0 && writtenTimes_.size() > std::size_t(control_.purgeWrite))
    {
        if (writtenTimes_.front() != "0") removeTimeDirectory(caseDir_, writtenTimes_.front());
        writtenTimes_.pop_front();
    }
    writeTimeSeries(caseDir_);
    std::cout << "Writing time " << name << "\n";
}

void mpsSolver::writeLastGoodState()
{
    if (lastGoodWritten_) return;
    std::swap(particles_, lastGood_);
    std::swap(time_, lastGoodTime_);
    std::swap(index_, lastGoodIndex_);
    std::swap(unfittedDeltaT_, lastGoodDeltaT_);
    std::swap(maxAcceleration_, lastGoodAcceleration_);
    writeFields();
    std::swap(particles_, lastGood_);
    std::swap(time_, lastGoodTime_);
    std::swap(index_, lastGoodIndex_);
    std::swap(unfittedDeltaT_, lastGoodDeltaT_);
    std::swap(maxAcceleration_, lastGoodAcceleration_);
    lastGoodWritten_ = true;
}

std::string mpsSolver::functionObjectState() const
{
    std::string yaml;
    for (const auto& f : functionObjects_)
    {
        const std::string s = f->state();
        if (!s.empty()) yaml += f->name() + ":\n  " + s + "\n";
    }
    return yaml;
}
