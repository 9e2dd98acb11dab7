/*---------------------------------------------------------------------------*\
Class
    mps::activeAbsorption

Description
    Active absorption at a piston: the paddle corrects its motion from the
    water level it measures just in front of its face, so that the waves
    coming back from the flume go out through it instead of being reflected
    again. It is the near-field surface-elevation feedback of laboratory wave
    makers (Milgram 1970; Schaffer & Klopman 2000, J. Waterway Port Coastal
    Ocean Eng. 126(2)), in the time domain with a constant gain, as
    DualSPHysics' AWAS (Altomare et al. 2017, Coastal Eng. 127) does in
    shallow water.

    Before every step (from time t to t + dt) a gauge moving with the paddle,
    at x = face + d, measures the water column over the bed y_c
    (waveGauges::waterColumn: the bed does not move, and the lowest particle
    in the paddle's corner does) and compares it with the paddle's own wave
    there by linear theory:

        e = (y_c - y_still) - eta_target(t, d),

    y_still the column the gauge read in the starting state (water at rest),
    eta_target the progressive wave that the target motion makes
    (paddleWaves::surface). With the paddle absorbing, e is the wave arriving
    from the flume, and the correction

        U_c = -G (e - e_mean) - X_c / tau,   X_c += dt U_c,

    and the paddle moves by X_target + X_c at U_target + U_c.
    G = omega / (H/S)(kh) at the design period: the paddle velocity that makes
    a wave of unit elevation (sqrt(g / h) in shallow water), so that U_c makes
    the wave -e that cancels what a rigid paddle would reflect. e_mean is the
    mean of e over tau (an exponential average) and -X_c / tau pulls the
    paddle back: the slow changes of level at the gauge (the water settling,
    set-down) are not absorbed, and the paddle does not walk away. Both cost
    absorption of about 1 / (omega tau) in reflection coefficient.

    The wave arriving reaches the face d / c after the gauge (c its phase
    speed), so the paddle answers it a little early: a reflection
    coefficient of tan(k d / 2) by linear theory (0.08 for the 1-s wave in
    0.2 m of water at d = 3 l0 = 0.03 m). Taking e from d / c before, which
    linear theory says cancels that, did worse in MPS (doc/irregularSeas.md:
    the water next to the moving paddle answers short waves twice as
    strongly as potential flow, and the delay brought the feedback near
    instability at 4 to 6 Hz), and the gauge cannot be nearer: its kernel
    reaches 2 l0 either side, and the first l0 is the paddle's.

    The correction is part of the step's state: a step repeated with a
    shorter deltaT starts from the state before it, and a restart reads it
    from uniform/waveMaker of its time.

    Usage (constant/waveProperties, in a piston's waveMaker entry)
        activeAbsorption: true        # default: true for irregular waves, false for regular
        # or its settings:
        activeAbsorption:
          gauge: 0.03                 # d [m] in front of the paddle's face, default 3 l0
          gainPeriod: 1.0             # [s], default the wave period or the sea's peak period
          driftTime: 10               # tau [s], default 10 design periods
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/waveMaker/paddleSignal/paddleSignal.H"
#include "core/particles.H"
#include "parallel/communicator.H"

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

namespace mps
{

class dictionary;
struct paddleWaves;

class activeAbsorption
{
public:
    //- Where the correction is; copied with the step's state
    struct state
    {
        //- [s]
        scalar time = 0.0;
        //- X_c [m] and U_c [m/s], the velocity over the step that ended at `time`
        scalar displacement = 0.0, velocity = 0.0;
        //- e_mean [m], and the still water's column at the gauge y_still [m]
        scalar meanError = 0.0, stillLevel = 0.0;
    };

    //- The `activeAbsorption` entry of a piston making `waves` (absent: on for an irregular sea,
    //  off for regular waves); nothing when it is off
    static std::optional<activeAbsorption> read(const dictionary& waveMaker, const paddleWaves& waves, scalar g,
                                                scalar l0);

    //- The still-water level at the gauge, from the starting state at time t (the paddle's face at
    //  faceX)
    void start(const particles& p, scalar faceX, scalar t);

    //- The correction from the state's time to t, from the water p of the state's time (the face
    //  at faceX), summed over the ranks of comm: blowUp when the gauge finds no water
    void advance(const particles& p, scalar faceX, scalar t,
                 const parallel::communicator& comm = parallel::communicator::self());

    scalar displacement() const { return state_.displacement; }
    scalar velocity() const { return state_.velocity; }

    const state& current() const { return state_; }
    void restore(const state& s) { state_ = s; }

    //- The state as uniform/waveMaker writes it (YAML), and back
    std::string stateText() const;
    void restoreState(const dictionary& d);

    //- "active absorption: gauge d = ... m, G = ... 1/s at T = ... s, drift time ... s"
    std::string text() const;

    //- Log a row a step to `file` (columns in its header), from the next writeRow on
    void openLog(const std::filesystem::path& file);
    //- The row of the step the correction last took (after a step is kept)
    void writeRow();

    //- [m] in front of the face
    scalar gaugeDistance() const { return distance_; }

private:
    activeAbsorption(const dictionary& d, const paddleWaves& waves, scalar g, scalar l0);

    std::unique_ptr<paddleSignal> target_;
    scalar l0_, distance_, gainPeriod_, gain_, driftTime_;
    //- Where the gauge is set (or the dictionary, for its default), for a message
    std::string whereGauge_;
    state state_;
    //- What the last step measured, for the log: eta_m, eta_target [m]
    scalar measured_ = 0.0, targetSurface_ = 0.0;
    std::ofstream log_;
};

} // namespace mps
