/*---------------------------------------------------------------------------*\
Class
    mps::waveMaker

Description
    A moving paddle at the seaward end of a flume, the family of
    `waveMaker.type` in constant/waveProperties. The paddle is a named wall
    region of system/particleDict: its wall and dummy particles move rigidly
    as the model's motion has them, driven by a paddleSignal. Waves run
    towards +x.

    The rest position of every paddle particle is recovered from the
    starting state, so a restart continues the same motion exactly; a paddle
    that absorbs (activeAbsorption) reads its correction from
    uniform/waveMaker of the starting time first.

    Usage (constant/waveProperties)
        waveMaker:
          type: piston           # a registered model (mpsOvertoppingFoam -listModels)
          paddle: paddle         # wall region of system/particleDict
          ...                    # the entries of the model
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/waveMaker/activeAbsorption/activeAbsorption.H"
#include "boundary/waveMaker/irregularSea/irregularSea.H"
#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "parallel/communicator.H"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

namespace mps
{

class waveMaker
{
public:
    //- What a wave maker is built from besides its dictionary
    struct context
    {
        std::filesystem::path caseDir;
        //- The starting state, at time `time` [s]
        const particles& p;
        scalar time;
        //- |g| [m/s^2]
        scalar g;
        //- The particle spacing [m], and the name of the starting time's directory
        scalar l0;
        std::string startName;
        //- The run's end [s]: over [time, endTime] the paddle's travel is checked against the bed
        //  behind it (not checked when it is not after `time`)
        scalar endTime = 0.0;
    };

    static constexpr const char* familyName = "wave maker";
    //- Constructors by name: (the waveMaker dictionary, context)
    using table = runTimeSelectionTable<waveMaker, const dictionary&, const context&>;

    //- The wave maker of constant/waveProperties, or null when it has none; the paddle's rest
    //  positions come from the starting state
    static std::unique_ptr<waveMaker> New(const dictionary& waveProperties, const context& c);

    //- Reads `paddle` (a region of c.p)
    waveMaker(const dictionary& dict, const context& c);
    virtual ~waveMaker() = default;

    //- Record the rest position of every paddle particle, p being the state at time t
    void setRestPositions(const particles& p, scalar t);
    //- The rest positions a run wrote (`restPositions` of uniform/waveMaker), for every paddle
    //  particle of p
    void readRestPositions(const dictionary& d, const particles& p);

    //- Put the paddle particles where the motion has them at time t, with its velocity; p is the
    //  state the paddle's correction (if it absorbs) measures the water of, the state at the time
    //  the correction has reached
    void move(particles& p, scalar t);

    //- Position and velocity at time t of the paddle point whose rest position is x0
    virtual vector position(const vector& x0, scalar t) const = 0;
    virtual vector velocity(const vector& x0, scalar t) const = 0;

    const paddleSignal& signal() const { return *signal_; }

    //- The irregular sea the paddle makes; null for other waves
    const irregularSea* sea() const { return sea_ ? &*sea_ : nullptr; }

    //- The paddle's active absorption; null when it has none
    activeAbsorption* absorber() { return absorber_ ? &*absorber_ : nullptr; }
    const activeAbsorption* absorber() const { return absorber_ ? &*absorber_ : nullptr; }

    //- What a restart needs besides the particles (YAML for uniform/waveMaker): the paddle's rest
    //  positions, and the absorber's state
    std::string state() const;

    //- After a step is kept: the row of the absorption's log, when it has one open
    void writeLog()
    {
        if (absorber_) absorber_->writeRow();
    }

    //- "paddle 'name', " and the model's own description
    std::string description() const;

    //- The ranks the particles are distributed over from now on: the paddle's face and the
    //  absorber's gauge are measured over all of them (until then, and in a serial run, this rank
    //  holds every particle)
    void setCommunicator(const parallel::communicator& comm) { comm_ = comm; }

protected:
    //- The rest position of the paddle point that is at x at time t
    virtual vector restPosition(const vector& x, scalar t) const = 0;

    //- Set by the model's constructor: the signal that drives the paddle, and the model and its
    //  motion for the log
    std::unique_ptr<paddleSignal> signal_;
    std::string motion_;
    //- Set by a model that makes an irregular sea
    std::optional<irregularSea> sea_;
    //- Set by a model whose paddle absorbs
    std::optional<activeAbsorption> absorber_;

private:
    //- The entries the water contradicts are errors: waterDepth against the water in front of the
    //  paddle (at a fresh start), a wave height not less than the depth
    void checkAgainstTheWater(const dictionary& d, const context& c) const;
    //- At a fresh start, the paddle's travel over the run (for the log) and an error when its face
    //  goes back past the end of the bed under the water
    void checkTheBedBehind(const dictionary& d, const context& c);
    //- The lowest and highest fluid particle within 3 l0 in front of the paddle's face (lowest >
    //  highest when there is none)
    std::pair<scalar, scalar> waterAtThePaddle(const particles& p, scalar l0) const;
    //- The front of the paddle (its largest x) in p
    scalar faceX(const particles& p) const;

    std::string paddle_;
    //- "; over the run ..." for the log: where the signal takes the paddle
    std::string travel_;
    std::int32_t region_;
    std::unordered_map<std::int64_t, vector> restPosition_;
    parallel::communicator comm_ = parallel::communicator::self();
};

} // namespace mps
