#include "mpsSolver.H"

#include "io/dictionary.H"

#include <algorithm>
#include <iostream>

using namespace mps;

void mpsSolver::writeFields()
{
    markOutputLayers();
    phaseTimers::scope timer(timers_, phaseTimers::output);
    const std::string name = timeName(time_, control_.timePrecision);
    info_.time = time_;
    writeTimeDirectory(caseDir_, name, particles_, info_,
                       {time_, index_, unfittedDeltaT_, maxAcceleration_, functionObjectState()},
                       control_.writeFields ? &*control_.writeFields : nullptr);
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

bool mpsSolver::writes(const std::string& field) const
{
    return !control_.writeFields
           || std::find(control_.writeFields->begin(), control_.writeFields->end(), field)
                  != control_.writeFields->end();
}

void mpsSolver::checkWriteFields(const timeControl& control) const
{
    if (!control.writeFields) return;
    for (const std::string& field : *control.writeFields)
    {
        std::string needs;
        if (field == "surfaceLayer" && !freeSurface_->hasOwnLayer() && !surfaceTension_)
            needs = "freeSurface.type auxiliaryCell8 or a surface-tension model in system/mpsSchemes";
        else if (field == "spray" && !spray_)
            needs = "freeSurface.spray auxiliaryCell24 in system/mpsSchemes";
        else if ((field == "curvature" || field == "normal" || field == "surfaceTension") && !surfaceTension_)
            needs = "a surface-tension model in system/mpsSchemes and sigma in constant/transportProperties";
        if (!needs.empty())
            dictionary::read(caseDir_, "system/controlDict")
                .fail("writeFields",
                      "keyword 'writeFields': field '" + field + "' is not computed in this case; it needs " + needs);
    }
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
