#include "mpsSolver.H"

#include "io/dictionary.H"
#include "neighbour/neighbourList.H"

#include <algorithm>
#include <iostream>

using namespace mps;

void mpsSolver::markOutputLayers()
{
    // Output-only classification, at write times, at the written positions, from the delta0 flags
    // of the step (computed at the predicted positions r*). With surface tension on, the written
    // surfaceLayer, curvature and normal are those of the start of the step that acted. The
    // 24-cell block reaches further than the step's list, so it gets a list of its own.
    // Fields left out of writeFields are not classified.
    const bool layer = freeSurface_->hasOwnLayer() && !surfaceTension_ && writes("surfaceLayer");
    const bool spray = spray_ && writes("spray");
    if (!layer && !spray) return;
    phaseTimers::scope timer(timers_, phaseTimers::surfaceClassification);
    neighbourList cellList;
    cellList.build(particles_.position, (spray ? spray_->reach() : freeSurface_->layerReach()) * (1.0 + 1e-9));
    if (layer)
        freeSurface_->markSurfaceLayer(
            particles_, cellList, particles_.fields.get<std::uint8_t>(freeSurface::freeSurfaceCriterion::layerField));
    if (spray) spray_->markSpray(particles_, cellList, particles_.fields.get<std::uint8_t>(spray_->sprayField));
}

void mpsSolver::writeFields()
{
    markOutputLayers();
    phaseTimers::scope timer(timers_, phaseTimers::output);
    const std::string name = timeName(time_, control_.timePrecision);
    info_.time = time_;
    // Over several ranks each writes its own particles as a piece (collective)
    writeTimeDirectory(caseDir_, name, particles_, info_,
                       {time_, index_, unfittedDeltaT_, maxAcceleration_, functionObjectState(),
                        waveMaker_ ? waveMaker_->state() : std::string()},
                       control_.writeFields ? &*control_.writeFields : nullptr, comm(), particles_.owned());
    if (writtenTimes_.empty() || writtenTimes_.back() != name) writtenTimes_.push_back(name);
    // purgeWrite keeps the newest N times written by this run, as OpenFOAM.
    while (control_.purgeWrite > 0 && writtenTimes_.size() > std::size_t(control_.purgeWrite))
    {
        if (writtenTimes_.front() != "0" && comm().master()) removeTimeDirectory(caseDir_, writtenTimes_.front());
        writtenTimes_.pop_front();
    }
    if (comm().master()) writeTimeSeries(caseDir_);
    std::cout << "Writing time " << name << "\n";
    // A run restarted from this time has no kept preconditioner and partitions its pieces anew
    // (createFields); the run that wrote it does the same, so that the two take the same steps
    // to the bit.
    projection_->startAfresh();
    partitioned_ = false;
}

void mpsSolver::writeLastGoodState()
{
    if (rollback_.written()) return;
    const stepRollback::state now = currentState();
    restore(rollback_.saved());
    writeFields();
    restore(now);
    rollback_.markWritten();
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
    // What this case can write: the restart fields, the number density and free-surface flags,
    // and the fields its models added.
    std::vector<std::string> valid = restartFields();
    valid.insert(valid.end(), {"numberDensity", "freeSurface"});
    for (const std::string& name : particles_.fields.writtenNames()) valid.push_back(name);
    // The fields of models this case does not use, and what computes them
    const std::vector<std::pair<std::string, std::string>> elsewhere{
        {"surfaceLayer", "freeSurface.type auxiliaryCell8 or a surface-tension model in system/mpsSchemes"},
        {"spray", "freeSurface.spray auxiliaryCell24 in system/mpsSchemes"},
        {"curvature", "a surface-tension model in system/mpsSchemes and sigma in constant/transportProperties"},
        {"normal", "a surface-tension model in system/mpsSchemes and sigma in constant/transportProperties"},
        {"surfaceTension", "a surface-tension model in system/mpsSchemes and sigma in constant/transportProperties"}};
    const dictionary controlDict = dictionary::read(caseDir_, "system/controlDict");
    const std::vector<std::string> listed = controlDict.getWords("writeFields");
    for (std::size_t k = 0; k < listed.size(); ++k)
    {
        const std::string& field = listed[k];
        if (std::find(valid.begin(), valid.end(), field) != valid.end()) continue;
        const auto other =
            std::find_if(elsewhere.begin(), elsewhere.end(), [&](const auto& e) { return e.first == field; });
        if (other != elsewhere.end())
            throw inputError(controlDict.whereEntry("writeFields", k) + ": keyword 'writeFields': field '" + field
                             + "' is not computed in this case; it needs " + other->second);
        std::vector<std::string> known = valid;
        for (const auto& e : elsewhere) known.push_back(e.first);
        std::sort(valid.begin(), valid.end());
        std::string list;
        for (const auto& v : valid) list += (list.empty() ? "" : " ") + v;
        throw inputError(controlDict.whereEntry("writeFields", k) + ": keyword 'writeFields', entry "
                         + std::to_string(k + 1) + ": unknown value '" + field + "'; did you mean '"
                         + nearest(field, known) + "'? valid in this case: (" + list + ")");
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
