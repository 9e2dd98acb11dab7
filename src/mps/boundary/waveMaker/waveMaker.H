/*---------------------------------------------------------------------------*\
Class
    mps::waveMaker

Description
    A moving paddle at the seaward end of a flume, driven by
    constant/waveProperties. The paddle is a named wall region of
    system/particleDict (its wall and dummy particles move rigidly): a piston
    translates along x by X(t), a flap rotates about a hinge on the bed by
    theta(t) (positive: the top moves towards +x). Waves run towards +x.

    Motions:
      piston      regular waves; stroke S = H / (H/S) by the linear transfer
                  function at kh from the dispersion relation, X = S/2 sin(omega t)
                  times a ramp 0.5 (1 - cos(pi t / rampTime)) over rampTime
      solitary    Goring's paddle motion for a solitary wave of height H in
                  depth h: dX/dt = c eta(X, t) / (h + eta(X, t)),
                  eta = H sech^2(kappa (c t - X) - 3.8), integrated by RK4
      paddleFile  X(t) from a file of rows `t X` (X the displacement from the rest
                  position, m), linear between rows, as a laboratory record
      flap        regular waves; stroke S at the still-water level by the flap
                  transfer function, tan theta = X(t) / h with X as for the piston

    The rest position of every paddle particle is recovered from the starting
    state, so a restart continues the same motion exactly.

    Usage (constant/waveProperties)
        waveMaker:
          type: piston           # piston | solitary | paddleFile | flap
          paddle: paddle         # wall region of system/particleDict
          waveHeight: 0.05       # H [m]     (piston, solitary, flap)
          wavePeriod: 1.2        # T [s]     (piston, flap)
          waterDepth: 0.3        # h [m]     (piston, solitary, flap)
          rampTime: 2.4          # [s], default 2 T (piston, flap)
          hinge: [0, 0]          # [m]       (flap)
          file: constant/paddleMotion.dat   # (paddleFile, relative to the case)
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace mps
{

class dictionary;

//- A scalar signal of time and its rate: the piston displacement or the flap's X(t)
class paddleSignal
{
public:
    virtual ~paddleSignal() = default;
    virtual scalar value(scalar t) const = 0;
    virtual scalar rate(scalar t) const = 0;
};

//- S/2 sin(omega t) under a (1 - cos) ramp
class regularSignal : public paddleSignal
{
public:
    regularSignal(scalar amplitude, scalar period, scalar rampTime);
    scalar value(scalar t) const override;
    scalar rate(scalar t) const override;

private:
    scalar amplitude_, omega_, rampTime_;
};

//- Goring's solitary-wave paddle motion, tabulated by RK4 and interpolated by cubic Hermite
class solitarySignal : public paddleSignal
{
public:
    solitarySignal(scalar waveHeight, scalar depth, scalar g);
    scalar value(scalar t) const override;
    scalar rate(scalar t) const override;
    //- Time after which the paddle stands still [s]
    scalar duration() const { return dt_ * (x_.size() - 1); }
    //- Rate of the ODE at displacement X and time t
    scalar odeRate(scalar X, scalar t) const;

private:
    scalar H_, h_, c_, kappa_, dt_;
    std::vector<scalar> x_, v_;
};

//- Piecewise linear X(t) read from a file of `t X` rows
class tableSignal : public paddleSignal
{
public:
    //- Throws inputError naming file:line for a bad row or times that do not increase
    explicit tableSignal(const std::filesystem::path& file);
    scalar value(scalar t) const override;
    scalar rate(scalar t) const override;

private:
    std::vector<scalar> t_, x_;
};

class waveMaker
{
public:
    enum class kind
    {
        piston,
        flap
    };

    waveMaker(kind k, std::unique_ptr<paddleSignal> signal, std::int32_t region, const vector& hinge, scalar depth,
              std::string description);

    //- The wave maker of constant/waveProperties, or null when the case has none; the paddle's
    //  rest positions come from p at time t
    static std::unique_ptr<waveMaker> New(const dictionary& waveProperties, const std::filesystem::path& caseDir,
                                          const particles& p, scalar t, scalar g);

    //- Record the rest position of every paddle particle, p being the state at time t
    void setRestPositions(const particles& p, scalar t);

    //- Put the paddle particles where the motion has them at time t, with its velocity
    void move(particles& p, scalar t) const;

    //- Position and velocity at time t of the paddle point whose rest position is x0
    vector position(const vector& x0, scalar t) const;
    vector velocity(const vector& x0, scalar t) const;

    const paddleSignal& signal() const { return *signal_; }
    const std::string& description() const { return description_; }

private:
    //- theta(t) of a flap, 0 for a piston; and its rate
    scalar angle(scalar t) const;
    scalar angleRate(scalar t) const;

    kind kind_;
    std::unique_ptr<paddleSignal> signal_;
    std::int32_t region_;
    vector hinge_;
    scalar depth_;
    std::string description_;
    std::unordered_map<std::int64_t, vector> restPosition_;
};

} // namespace mps
