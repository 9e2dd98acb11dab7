/*---------------------------------------------------------------------------*\
Class
    mps::functionObjects::incompressibility

Description
    How far the run is from incompressible, every step: the number-density
    error |n*_i - n0| / n0 of the predicted step (the PPE's source), mean and
    largest over the interior fluid particles (fluid, not free surface: at the
    surface n* < n0 is geometry, not compression), and the bulk water volume

        V = N l0^d n0 / <n*>_interior

    against the volume the run started with, N0 l0^d (N fluid particles,
    N0 of them at the start; water removed on leaving the domain shows as a
    volume change too). Together with the solver's wall time this places a
    run on an error-against-run-time plot.

    Every run of mpsOvertoppingFoam logs it (postProcessing/incompressibility/)
    unless the case has its own entry of that name in `functions`:

        incompressibility:
          type: incompressibility
          writeControl: timeStep
          writeInterval: 10

    Columns: Time [s], mean and max |n* - n0|/n0 [-], interior particles [-],
    V / V0 - 1 [-]; the row of the starting state is NaN (no n* yet). The start count N0 is kept in
uniform/functionObjects for restarts.
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/functionObject/functionObject.H"

namespace mps::functionObjects
{

class incompressibility : public functionObject
{
public:
    incompressibility(const std::string& name, const dictionary& d, const functionObjectContext& context);

    struct figures
    {
        scalar meanError = 0.0;
        scalar maxError = 0.0;
        std::size_t interior = 0;
        //- V / V0 - 1
        scalar volumeChange = 0.0;
    };
    //- The figures of particles p against a start of n0Fluid fluid particles (over the ranks of
    //  comm: each its own particles)
    static figures measure(const particles& p, scalar n0, std::size_t n0Fluid,
                           const parallel::communicator& comm = parallel::communicator::self());

    bool distributed() const override { return true; }

    std::string state() const override;
    void restoreState(const dictionary& d) override;

protected:
    void update(particles& p, scalar time, scalar dt) override;
    void writeRow(std::ostream& os, const particles& p, scalar time) override;

private:
    scalar n0_;
    //- Fluid particles at the start of the run that began the history (0 until the first step)
    std::size_t startFluid_ = 0;
    //- The particles hold the n* of a step (not the starting state, whose row is NaN)
    bool afterStep_ = false;
};

} // namespace mps::functionObjects
