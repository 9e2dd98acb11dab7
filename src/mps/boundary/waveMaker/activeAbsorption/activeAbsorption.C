#include "boundary/waveMaker/activeAbsorption/activeAbsorption.H"

#include "boundary/waveMaker/irregularSea/irregularSea.H"
#include "boundary/waveMaker/waveTheory/waveTheory.H"
#include "core/blowUp.H"
#include "functionObjects/waveGauges/waveGauges.H"
#include "io/dictionary.H"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace mps
{

std::optional<activeAbsorption> activeAbsorption::read(const dictionary& d, const paddleWaves& waves, scalar g,
                                                       scalar l0)
{
    const std::string key = "activeAbsorption";
    if (d.found(key) && d.node()[key].IsMap()) return activeAbsorption(d.subDict(key), waves, g, l0);
    if (!d.getOrDefault<bool>(key, waves.sea.has_value())) return std::nullopt;
    return activeAbsorption(dictionary::parse("{}\n", d.fileName()), waves, g, l0);
}

activeAbsorption::activeAbsorption(const dictionary& d, const paddleWaves& waves, scalar g, scalar l0) : l0_(l0)
{
    if (!(l0 > 0.0)) throw std::logic_error("activeAbsorption: the particle spacing l0 is not known");
    distance_ = d.getOrDefault<double>("gauge", 3.0 * l0);
    whereGauge_ = d.where("gauge");
    // The gauge's kernel reaches 2 l0 either side: behind the face it would find no water.
    if (!(distance_ >= 2.0 * l0 * (1.0 - 1e-9) && std::isfinite(distance_)))
        d.fail("gauge", "keyword 'gauge': expected a distance [m] of at least 2 l0 = " + dictionary::text(2.0 * l0)
                            + " m in front of the paddle's face");
    gainPeriod_ = d.getOrDefault<double>("gainPeriod", waves.period());
    if (!(gainPeriod_ > 0.0 && std::isfinite(gainPeriod_)))
        d.fail("gainPeriod", "keyword 'gainPeriod': expected a positive period [s]");
    driftTime_ = d.getOrDefault<double>("driftTime", 10.0 * waves.period());
    if (!(driftTime_ > 0.0 && std::isfinite(driftTime_)))
        d.fail("driftTime", "keyword 'driftTime': expected a positive time [s]");
    d.checkUnknownKeys();
    const scalar omega = 2.0 * std::numbers::pi / gainPeriod_;
    const scalar k = waveTheory::waveNumber(gainPeriod_, waves.depth, g);
    gain_ = omega / waveTheory::pistonTransfer(k * waves.depth);
    target_ = waves.surface(distance_);
}

void activeAbsorption::start(const particles& p, scalar faceX, scalar t)
{
    const scalar y = functionObjects::waveGauges::waterColumn(p, faceX + distance_, l0_);
    if (!(y > 0.0))
    {
        std::ostringstream s;
        s << whereGauge_ << ": activeAbsorption: no water at its gauge, x = " << faceX + distance_ << " m ("
          << distance_ << " m in front of the paddle's face at x = " << faceX
          << " m), in the starting state; expected the paddle to stand in the water";
        throw inputError(s.str());
    }
    state_ = state{};
    state_.time = t;
    state_.stillLevel = y;
}

void activeAbsorption::advance(const particles& p, scalar faceX, scalar t, const parallel::communicator& comm)
{
    // The first positioning, at the state's own time, changes nothing.
    if (!(t > state_.time)) return;
    const scalar dt = t - state_.time;
    const scalar y = functionObjects::waveGauges::waterColumn(p, faceX + distance_, l0_, comm);
    if (!(y > 0.0))
    {
        std::ostringstream s;
        s << "active absorption: no water at the paddle's gauge, x = " << faceX + distance_ << " m (" << distance_
          << " m in front of its face), at time " << state_.time << " s";
        throw blowUp(s.str());
    }
    measured_ = y - state_.stillLevel;
    targetSurface_ = target_->value(state_.time);
    const scalar error = measured_ - targetSurface_;
    state_.meanError += (1.0 - std::exp(-dt / driftTime_)) * (error - state_.meanError);
    state_.velocity = -gain_ * (error - state_.meanError) - state_.displacement / driftTime_;
    state_.displacement += dt * state_.velocity;
    state_.time = t;
}

std::string activeAbsorption::stateText() const
{
    std::ostringstream s;
    s.precision(17); // round trip: a restart goes on as the run would have
    s << "  time: " << state_.time << "\n  displacement: " << state_.displacement << "\n  velocity: " << state_.velocity
      << "\n  meanError: " << state_.meanError << "\n  stillLevel: " << state_.stillLevel << "\n";
    return s.str();
}

void activeAbsorption::restoreState(const dictionary& d)
{
    state s;
    s.time = d.get<double>("time");
    s.displacement = d.get<double>("displacement");
    s.velocity = d.get<double>("velocity");
    s.meanError = d.get<double>("meanError");
    s.stillLevel = d.get<double>("stillLevel");
    d.checkUnknownKeys();
    state_ = s;
}

void activeAbsorption::openLog(const std::filesystem::path& file)
{
    std::filesystem::create_directories(file.parent_path());
    log_.open(file);
    if (!log_) throw std::runtime_error("cannot write " + file.string());
    log_ << "# The paddle's active absorption: " << text() << "\n"
         << "# Time: the end of the step; eta at the gauge, measured and the target's, and e_mean the mean of\n"
         << "# their difference, at its start; U_c the correction over the step, X_c where it has brought the paddle\n"
         << "# Time [s]\teta [m]\teta_target [m]\te_mean [m]\tU_c [m/s]\tX_c [m]\n"
         << std::setprecision(10);
}

void activeAbsorption::writeRow()
{
    if (!log_.is_open()) return;
    log_ << state_.time << '\t' << measured_ << '\t' << targetSurface_ << '\t' << state_.meanError << '\t'
         << state_.velocity << '\t' << state_.displacement << '\n';
}

std::string activeAbsorption::text() const
{
    std::ostringstream s;
    s << "active absorption: gauge " << distance_ << " m in front of the face, gain " << gain_
      << " 1/s (T = " << gainPeriod_ << " s), drift time " << driftTime_ << " s";
    return s.str();
}

} // namespace mps
