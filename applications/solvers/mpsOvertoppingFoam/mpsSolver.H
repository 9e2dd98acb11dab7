/*---------------------------------------------------------------------------*\
Class
    mpsSolver

Description
    The standard MPS time step of mpsOvertoppingFoam (Koshizuka & Oka 1996),
    one stage per file; run() in mpsOvertoppingFoam.C holds the list of
    stages, and no stage calls another:

        setDeltaT.C          the time step from its stability limits and the write times, and
                             the acceleration of the step taken, which limits the next
        surfaceLayer.C       surface layer and surface tension at the start of a step
        predictor.C          explicit viscosity, gravity, surface tension and velocity filter, u* and r*, regularisation
        pressureCorrector.C  the pressure step (pressure::projection): n*, free surface, PPE,
                             solve, u = u* - dt/rho grad p, r = r* + dt u'
        checkParticles.C     NaN and escape diagnosis; removal of water leaving an open domain
        writeFields.C        time directories with the output-only classifications, the .pvd
                             series, purgeWrite
        createFields.C       reads the case and the starting state

    and the helpers they share: neighbours.C (the neighbour lists, and over
    several MPI ranks the migration and the halo, parallel/particleDistribution),
    stepRollback.H (the state a refused step goes back to), runStatistics
    (the summary at the end).
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/absorption/absorption/absorption.H"
#include "boundary/waveMaker/waveMaker/waveMaker.H"
#include "core/blowUp.H"
#include "core/phaseTimers.H"
#include "core/physicalProperties.H"
#include "freeSurface/freeSurfaceCriterion/freeSurfaceCriterion.H"
#include "freeSurface/sprayCriterion/sprayCriterion.H"
#include "functionObjects/functionObject/functionObject.H"
#include "io/timeDirectories.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"
#include "operators/laplacian/laplacianModel/laplacianModel.H"
#include "operators/operators.H"
#include "parallel/domainDecomposition.H"
#include "parallel/particleDistribution.H"
#include "pressure/pressureSolver.H"
#include "pressure/projection/projection.H"
#include "regularisation/particleRegularisation/particleRegularisation.H"
#include "regularisation/velocityFilter/velocityFilter.H"
#include "runStatistics.H"
#include "stepRollback.H"
#include "surfaceTension/surfaceTensionModel/surfaceTensionModel.H"
#include "time/timeControl.H"

#include <deque>
#include <filesystem>
#include <memory>
#include <stdexcept>

class mpsSolver
{
public:
    //- parallel: distributed over the MPI ranks of the run (-parallel; system/decomposeParDict)
    explicit mpsSolver(const std::filesystem::path& caseDir, bool parallel = false);

    //- The time loop; returns the exit status
    int run();

private:
    // Stages of a step
    void setDeltaT();
    struct deltaTLimit
    {
        mps::scalar value;
        const char* name;
    };
    //- The step limits that keep the scheme stable at fluid speed uMax and acceleration aMax:
    //  Courant, viscous diffusion, capillary waves (surface tension on), acceleration
    std::vector<deltaTLimit> stabilityLimits(const mps::timeControl& control, mps::scalar uMax, mps::scalar aMax) const;
    //- dt <= maxAccelerationNumber sqrt(l0 / aMax) (infinite for aMax = 0)
    mps::scalar accelerationLimit(const mps::timeControl& control, mps::scalar aMax) const;
    mps::scalar maxFluidSpeed() const;
    //- A fixed deltaT (adjustTimeStep false) over a limit the run will meet is an input error
    void checkFixedDeltaT(const mps::timeControl& control) const;
    //- Build the neighbour lists at the present positions (reorder: sort the particles by cell
    //  first). Over several ranks (collective) the halo is built again first, after the particles
    //  that left the sub-domain migrated (migrate: at the start of a step, when no stage holds
    //  particle indices), and the particles are partitioned again when the load is off balance.
    void updateNeighbours(bool reorder, bool migrate = false);
    //- Over several ranks: the halo copies take their owners' values of every field (collective)
    void updateHalo();
    //- Over several ranks: partition the particles again (Zoltan2) when the largest rank holds
    //  more than maxImbalance times the mean (or when there is no partition yet)
    void balance();
    //- The ranks of the run (one in a serial run)
    const mps::parallel::communicator& comm() const { return distribution_.comm(); }
    //- What of the case the run over several ranks does not have yet is an input error
    void checkDistributable() const;
    //- Has a particle moved more than half the skin since the lists were built?
    bool neighboursOutdated() const;
    //- Distance the neighbour list must reach for every model in use [m], without the skin
    mps::scalar listRadius() const;
    //- Distance from a sub-domain the halo holds copies within [m], without the skin: the list
    //  radius, or the output classification's reach where that is longer
    mps::scalar haloWidth() const;
    void surfaceTensionForce();
    void markOutputLayers();
    void predictor();
    void pressureCorrector();
    //- The largest fluid acceleration of the step just taken, for the next step's limit
    void measureAcceleration();
    //- Throws blowUp for a non-finite or escaped particle; returns the number of fluid particles
    //  removed on leaving an open domain (the neighbour lists are then out of date)
    std::size_t checkParticles();
    //- Did the step just taken accelerate the water more than its dt allows (adjustTimeStep on)?
    bool tooStiff() const;
    //- The state the step starts from, and going back to it
    stepRollback::state currentState() const;
    void restore(const stepRollback::state& s);
    void writeFields();
    //- Is the optional field written (controlDict writeFields)?
    bool writes(const std::string& field) const;
    //- A listed field this case does not compute is an input error
    void checkWriteFields(const mps::timeControl& control) const;
    void rereadControlDict();
    //- Write the state the step started from, unless it is on disk already
    void writeLastGoodState();
    //- YAML of the function objects' history, for uniform/functionObjects
    std::string functionObjectState() const;

    // Case
    std::filesystem::path caseDir_;
    mps::timeControl control_;
    std::filesystem::file_time_type controlDictStamp_;
    mps::physicalProperties props_;
    mps::kernel::discretisation disc_;
    //- The Laplacian of the viscous term and of the PPE
    std::unique_ptr<mps::laplacianModel> laplacian_;
    std::unique_ptr<mps::freeSurface::freeSurfaceCriterion> freeSurface_;
    //- Null when spray is not classified
    std::unique_ptr<mps::freeSurface::sprayCriterion> spray_;
    std::unique_ptr<mps::surfaceTensionModel> surfaceTension_;
    //- The particles the surface-tension force acts on
    std::vector<std::uint8_t> tensionCarriers_;
    //- Null for none
    std::unique_ptr<mps::particleRegularisation> regularisation_;
    std::unique_ptr<mps::velocityFilter> velocityFilter_;
    //- Wave maker and absorption of constant/waveProperties; null when the case has none
    std::unique_ptr<mps::waveMaker> waveMaker_;
    //- The wave maker's active absorption; null without one
    mps::activeAbsorption* paddleAbsorber() const { return waveMaker_ ? waveMaker_->absorber() : nullptr; }
    std::unique_ptr<mps::absorption> absorption_;
    std::vector<std::unique_ptr<mps::functionObject>> functionObjects_;
    std::unique_ptr<mps::pressure::projection> projection_;
    //- Fluid particles that leave the domain box are removed and counted (else: the run stops)
    bool removeLeavingParticles_ = false;
    //- Skin of the Verlet neighbour list [m]
    mps::scalar skin_ = 0.0;
    //- Steps between re-sorts of the particles by cell: between them the PPE rows stay the same
    //  particles, so the pressure solver can keep its preconditioner
    int sortInterval_ = 20;

    // Distribution over MPI ranks (one rank: the whole)
    bool parallel_ = false;
    mps::parallel::decomposeParDict decomposition_;
    mps::parallel::particleDistribution distribution_;
    //- No partition made yet
    bool partitioned_ = false;
    //- The particles of each piece of the starting time, when several ranks wrote it
    std::vector<std::size_t> pieceSizes_;

    // State
    mps::particles particles_;
    mps::particleFileInfo info_;
    mps::scalar time_ = 0.0;
    long index_ = 0;
    long startIndex_ = 0;
    mps::scalar deltaT_ = 0.0;
    //- The step before fitting to a write time, which the growth limit works from
    mps::scalar unfittedDeltaT_ = 0.0;
    std::string deltaTLimit_;
    //- Largest fluid acceleration |u(n+1) - u(n)| / dt of the last step, for the acceleration limit
    mps::scalar maxAcceleration_ = 0.0;
    //- Velocities at the start of the step (fluid), from which the corrector measures it
    std::vector<mps::vector> stepStartVelocity_;
    //- Kinetic and potential energy the regularisation put into the fluid in this step [J/m in 2D]
    runStatistics::energyChange stepRegularisationEnergy_;
    //- Kinetic energy the velocity filter put into the fluid in this step [J/m in 2D]
    mps::scalar stepFilterEnergy_ = 0.0;
    //- Id of the particle with that acceleration
    std::int64_t fastestAccelerated_ = -1;
    mps::neighbourList list_;
    //- The pairs of list_ within the number-density and gradient radii (+ skin), for the kernels of
    //  radius 2.1 l0 that would otherwise skip two of every three pairs of list_; empty when those
    //  radii are the largest
    mps::neighbourList nearList_;
    const mps::neighbourList& nearList() const { return nearList_.indices().empty() ? list_ : nearList_; }
    std::vector<mps::vector> listPositions_;
    std::deque<std::string> writtenTimes_;
    stepRollback rollback_;

    // Statistics (built before the constructor reads the case: the memory of the libraries alone)
    runStatistics statistics_;
    mps::phaseTimers timers_;
};
