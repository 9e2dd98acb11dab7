/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::energy

Description
    Mechanical energy of the water per unit width (2D) or in total (3D):

        kinetic    K = sum_i m |u_i|^2 / 2
        potential  P = sum_i m (-g . x_i)       (datum: the origin)
        change     K + P - (K + P)_start

    with m = rho l0^d per fluid particle. Without a wave maker or an inflow
    no work is done on the water, so the change must stay at or below zero
    (viscosity, collisions and the scheme dissipate); a run whose energy
    grows is gaining it from the numerics. Water removed on leaving the
    domain takes its energy with it.

        energy:
          type: energy
          writeControl: timeStep
          writeInterval: 10

    Columns: Time [s], kinetic, potential, total, change since the start
    [J/m in 2D, J in 3D]. The starting total is kept in
    uniform/functionObjects for restarts.

    With `byClass: true` two more columns say where the change happens: the
    sum over the steps of each fluid particle's change of m |u|^2 / 2 - m g.x
    in the step, split by the particle's free-surface flag of that step (the
    pressure solve's p = 0 particles, and those below the surface). A
    particle that leaves the domain takes the change of its last step with
    it. The scheme's own gains and losses show up here: they need the
    energy to be followed every step, so the split is summed at every step
    whatever the writeInterval (doc/waves.md, the standing wave).
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

#include <string>

namespace mps::functionObjects
{

class energy : public functionObject
{
public:
    energy(const std::string& name, const dictionary& d, const functionObjectContext& context);

    struct figures
    {
        scalar kinetic = 0.0;
        scalar potential = 0.0;
    };
    //- The energies of the fluid particles of p, each of mass m, under gravity g
    static figures measure(const particles& p, scalar m, const vector& g,
                           const parallel::communicator& comm = parallel::communicator::self());

    bool distributed() const override { return true; }

    std::string state() const override;
    void restoreState(const dictionary& d) override;

protected:
    void update(particles& p, scalar time, scalar dt) override;
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    //- m |u|^2 / 2 - m g.x of fluid particle i
    scalar particleEnergy(const particles& p, std::size_t i) const;

    scalar mass_;
    vector g_;
    bool byClass_ = false;
    //- The particle field of each fluid particle's energy at the last step (byClass; it migrates
    //  with the particle over several ranks, and is not written)
    std::string lastEnergyField_;
    //- Summed changes of the particles flagged free surface, and of the others
    scalar surfaceChange_ = 0.0;
    scalar belowSurfaceChange_ = 0.0;
    //- Total of the state the history began with
    scalar startTotal_ = 0.0;
    bool started_ = false;
};

} // namespace mps::functionObjects
