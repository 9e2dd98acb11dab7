/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::forces

Description
    The force of the water on a structure, per metre of width: the pressure
    of the wall particles on the structure's faces integrated over them, and
    its moment about a given point (the overturning moment about a
    caisson's heel, say).

    The structure is the wall particles of a named wall region of
    system/particleDict, optionally only those in a box. Of them, those on a
    face carry it: a wall particle whose solid neighbours (wall and dummy,
    within 2.1 l0) all lie behind it, less than half a spacing in front of it
    along its normal. The normal points from the solid into the water, minus
    the direction of the solid neighbours' kernel-weighted mean; it is taken
    once, at the first step, from the walls of every rank (a paddle that
    translates keeps it). Each face
    particle stands for l0 of face half a spacing in front of it, and pushes
    the structure with p l0 along minus its normal. A face particle with no
    water on it has p = 0 and adds nothing.

    Columns: Time [s], Fx [N/m], Fy [N/m], M [N m/m] (the moment about
    `momentPoint`, counter-clockwise positive: a wave from -x pushing a wall
    about its landward heel gives M < 0). The run summary gives the largest
    Fx, Fy and |M| and when.

    Usage (system/controlDict, functions)
        wallForce:
          type: forces
          wall: flume                            # a wall region of system/particleDict
          box: {min: [3.7, 0.1], max: [4.0, 0.4]} # optional: only its particles in this box [m]
          momentPoint: [3.95, 0.15]              # [m], default the origin
          writeControl: runTime
          writeInterval: 0.01
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

namespace mps::functionObjects
{

class forces : public functionObject
{
public:
    forces(const std::string& name, const dictionary& d, const functionObjectContext& context);

    struct load
    {
        scalar Fx = 0.0, Fy = 0.0, M = 0.0;
    };
    //- The face particles of region `region` (in the box [boxMin, boxMax]): id -> the unit normal
    //  into the water
    static std::unordered_map<std::int64_t, vector> faces(const particles& p, int region, scalar l0,
                                                          const vector& boxMin, const vector& boxMax);
    //- The force and moment about c of the face particles' pressure
    static load integrate(const particles& p, const std::unordered_map<std::int64_t, vector>& faces, scalar l0,
                          const vector& c);

    std::string summary() const override;

    bool distributed() const override { return true; }

protected:
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    //- The wall and dummy particles of every rank, on each
    particles solidsOfAllRanks(const particles& p) const;

    std::string wall_, wallLocation_;
    vector boxMin_, boxMax_, momentPoint_;
    bool boxed_ = false;
    scalar l0_;
    std::optional<std::unordered_map<std::int64_t, vector>> faces_;
    struct extreme
    {
        scalar value = 0.0, time = std::numeric_limits<scalar>::quiet_NaN();
    };
    extreme Fx_, Fy_, M_;
};

} // namespace mps::functionObjects
