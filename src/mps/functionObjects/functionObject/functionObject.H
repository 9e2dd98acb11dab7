/*---------------------------------------------------------------------------*\
Class
    mps::functionObject

Description
    Something computed from the particles while the solver runs and logged to
    postProcessing/<name>/<startTime>/<type>.dat, a table with a `#` header
    naming the columns and their units (OpenFOAM's layout). Entries of the
    `functions` dictionary of system/controlDict:

        functions:
          overtopping:                 # the name: postProcessing/overtopping/...
            type: overtopping          # a registered type (mpsOvertoppingFoam -listModels)
            writeControl: timeStep     # timeStep (default) | runTime | adjustableRunTime
            writeInterval: 1           # steps, or seconds for runTime
            ...                        # the entries of the type

    A function object sees every step (execute) and writes a row when its
    write control says so. One whose results depend on the history (the
    overtopping counter) keeps a state in <time>/uniform/functionObjects, so
    a restart continues it.

    Over several MPI ranks every rank executes every function object on its
    own particles (p.owned()); the figures are reduced over the ranks
    (context.comm) and rank 0 writes the file. A type that does this says
    so (distributed()); the solver refuses the others with -parallel.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "parallel/communicator.H"

#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace mps
{

//- What a function object may need besides the particles
struct functionObjectContext
{
    std::filesystem::path caseDir;
    //- Name of the start time directory, where the logs of this run go
    std::string startTimeName;
    //- Particle spacing [m]
    scalar l0 = 0.0;
    //- Radius of the pressure gradient, for interpolation [m]
    scalar radius = 0.0;
    //- Number density of the full lattice, n0 of the number-density radius [-]
    scalar n0 = 0.0;
    //- Density [kg/m^3] and gravity [m/s^2]
    scalar rho = 0.0;
    vector g = vector::Zero();
    //- The ranks of the run (one in a serial run)
    parallel::communicator comm = parallel::communicator::self();
    //- The run's domain box (system/particleDict `domain`): where a particle may be
    vector domainMin = vector::Constant(-std::numeric_limits<scalar>::max());
    vector domainMax = vector::Constant(std::numeric_limits<scalar>::max());

    //- "" when x is in the domain box along the directions asked (all by default), else what the
    //  box is, for a message that names the entry
    std::string outsideDomain(const vector& x, bool alongXOnly = false) const;
};

class functionObject
{
public:
    static constexpr const char* familyName = "function object";
    //- Constructors by type: (name, the entry's dictionary, context)
    using table =
        runTimeSelectionTable<functionObject, const std::string&, const dictionary&, const functionObjectContext&>;

    functionObject(const std::string& name, const dictionary& d);
    virtual ~functionObject() = default;

    //- The function objects of the `functions` dictionary of system/controlDict (may be empty)
    static std::vector<std::unique_ptr<functionObject>> New(const dictionary& controlDict,
                                                            const functionObjectContext& context);

    //- After every time step (and once for the starting state, with dt = 0); p is not changed
    //  but for a function object's own fields of history (which migrate with the particles)
    void execute(particles& p, scalar time, scalar dt);

    const std::string& name() const { return name_; }

    //- History a restart needs, as YAML entries of a map (empty when there is none)
    virtual std::string state() const { return {}; }
    //- Take the history back from <time>/uniform/functionObjects
    virtual void restoreState(const dictionary&) {}

    //- Path of the log file
    const std::filesystem::path& file() const { return path_; }

    //- A line for the run summary (empty: none), e.g. the largest value of the run
    virtual std::string summary() const { return {}; }

    //- Does it reduce its figures over the ranks of a parallel run?
    virtual bool distributed() const { return false; }

protected:
    //- Without write control or file (tests)
    explicit functionObject(const std::string& name) : name_(name) {}

    //- Open postProcessing/<name>/<startTime>/<fileName>.dat and write the header lines (rank 0;
    //  the others compute the rows with it and write nothing)
    void openFile(const functionObjectContext& context, const std::string& fileName, const std::string& header);

    //- Every step: follow the particles (a history a particle goes in a field of its own)
    virtual void update(particles&, scalar /*time*/, scalar /*dt*/) {}
    //- At write times: the row after the time column, starting with a separator (on every rank)
    virtual void writeRow(std::ostream& os, const particles& p, scalar time) = 0;

    //- The ranks of the run
    const parallel::communicator& comm() const { return comm_; }

    //- The index among p.regionNames of the wall region `name` (its `wall` entry at `location`),
    //  or the input error that lists the regions
    static std::int32_t wallRegion(const particles& p, const std::string& name, const std::string& location);

private:
    bool due(scalar time);

    std::string name_;
    bool runTimeControl_ = false;
    scalar interval_ = 1.0;
    long steps_ = 0;
    scalar nextTime_ = 0.0;
    std::filesystem::path path_;
    std::ofstream out_;
    bool logging_ = false;
    parallel::communicator comm_ = parallel::communicator::self();
};

} // namespace mps
