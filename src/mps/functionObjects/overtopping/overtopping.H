/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::overtopping

Description
    Volume of water per unit width that passes over a structure's crest. A
    fluid particle is counted, once in the whole run, the first time it moves
    from the seaward to the landward side of the vertical line through the
    crest while above the crest (y > crest y); a particle that splashes back
    and crosses again is not counted again. Each counted particle carries the
    volume l0^2 per unit width (2D).

    Columns: Time [s], rate [m^2/s] (volume counted since the previous row per
    unit time), volume [m^2] (cumulative), particles [-] (cumulative count).

    Usage (system/controlDict, functions)
        overtopping:
          type: overtopping
          crest: [4.0, 0.36]     # a point on the crest [m]
          landward: right        # right (+x, default) or left
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

#include <cstdint>
#include <vector>

namespace mps::functionObjects
{

class overtopping : public functionObject
{
public:
    overtopping(const std::string& name, const dictionary& d, const functionObjectContext& context);
    //- Without a file, for tests
    overtopping(const vector& crest, int landwardSign, scalar l0);

    std::string state() const override;
    bool distributed() const override { return true; }
    void restoreState(const dictionary& d) override;

    //- Cumulative volume per unit width [m^2] and number of particles counted
    scalar volume() const { return scalar(counted_) * particleVolume_; }
    long counted() const { return counted_; }

    //- Follow the particles over a step (public for tests)
    void update(particles& p, scalar time, scalar dt) override;

protected:
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    bool landward(const vector& x) const { return sign_ * (x.x() - crest_.x()) > 0.0; }
    //- Grow the per-id flags to hold id
    void reserve(std::int64_t id);
    //- At the first call: the crest on a wall (within a spacing of a wall particle; they stand half
    //  a spacing inside the wall's faces), else an inputError at `crest`
    void checkOnAWall(const particles& p) const;

    vector crest_;
    int sign_ = 1;
    scalar particleVolume_ = 0.0;
    //- "file:line:column" of `crest` (empty: built without a dictionary, not checked)
    std::string crestWhere_;
    scalar l0_ = 0.0;
    //- Per particle id: 1 while landward of the crest; 1 once counted
    std::vector<std::uint8_t> wasLandward_, isCounted_;
    bool started_ = false;
    long counted_ = 0;
    long countedAtLastRow_ = 0;
    scalar lastRowTime_ = 0.0;
    bool hasLastRow_ = false;
};

} // namespace mps::functionObjects
