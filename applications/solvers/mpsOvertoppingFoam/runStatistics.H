/*---------------------------------------------------------------------------*\
Class
    runStatistics

Description
    What the run summary at the end of the log reports: the counts of the
    run (steps repeated, neighbour lists built, particles removed) and the
    memory it took, with the resident memory of the libraries at start-up
    and the code first run in the first step kept apart from the data, so
    that bytes per particle measure the particles.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/memoryUsage.H"
#include "core/phaseTimers.H"
#include "pressure/projection/projection.H"

#include <cstddef>
#include <ostream>

class runStatistics
{
public:
    //- Steps repeated with a shorter deltaT because they broke the acceleration limit
    long rejectedSteps = 0;
    long neighbourRebuilds = 0;
    //- Partitions of the particles over the ranks (Zoltan2), the first included
    long partitions = 0;
    //- Fluid particles removed on leaving the domain
    long removedParticles = 0;
    //- Energy put into the fluid (negative: taken out) [J, per metre of width in 2D]
    struct energyChange
    {
        double kinetic = 0.0;
        //- by moving particles up or down
        double potential = 0.0;

        energyChange& operator+=(const energyChange& other)
        {
            kinetic += other.kinetic;
            potential += other.potential;
            return *this;
        }
    };
    //- ... by the particle regularisation over the run
    energyChange regularisationEnergy;
    //- ... by the velocity filter over the run (kinetic only: it moves no particle), when there is one
    bool filtered = false;
    double filterEnergy = 0.0;

    //- After the first step of the run: the code of every phase is paged in by then
    void firstStepDone() { firstStepFileBytes_ = mps::fileBackedResidentBytes(); }

    //- The summary: speed, PPE iterations, counts, memory, the phases' times; simulatedSeconds:
    //  the simulated time the run covered
    void report(std::ostream& os, long steps, double simulatedSeconds, std::size_t particles,
                std::size_t fluidParticles, double wallSeconds, const mps::pressure::projection::statistics& solves,
                const mps::phaseTimers& timers) const;

private:
    //- Resident memory before the case was read: libraries, MPI, Kokkos [bytes]
    std::size_t startupResidentBytes_ = mps::residentBytes();
    //- Of the resident memory, pages of files (code and libraries): at start-up, and once the first
    //  step has run the code of every phase (the Trilinos solvers' code is paged in then) [bytes]
    std::size_t startupFileBytes_ = mps::fileBackedResidentBytes();
    std::size_t firstStepFileBytes_ = 0;
};
