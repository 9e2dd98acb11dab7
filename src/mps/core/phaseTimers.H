/*---------------------------------------------------------------------------*\
Class
    mps::phaseTimers

Description
    Wall time spent in each phase of the MPS step, for the end-of-run report
    and the benchmark. Every phase is reported, so that a module a case does
    not use shows that it costs nothing (0.000). Scopes do not nest.
\*---------------------------------------------------------------------------*/
#pragma once

#include "parallel/communicator.H"

#include <array>
#include <chrono>
#include <ostream>
#include <string_view>

namespace mps
{

class phaseTimers
{
public:
    enum phase
    {
        neighbourSearch,
        operators,
        explicitTerms,
        freeSurface,
        surfaceTension,
        waveMaker,
        absorption,
        assembly,
        preconditioner,
        solve,
        correction,
        surfaceClassification,
        output,
        //- Over several ranks: partition, migration and the halo built again (with the lists)
        migration,
        //- Over several ranks: the owners' values sent to the halo copies
        halo,
        nPhases
    };

    static constexpr std::array<std::string_view, nPhases> names{"neighbour search",
                                                                 "number density/operators",
                                                                 "explicit terms",
                                                                 "free surface",
                                                                 "surface tension",
                                                                 "wave maker",
                                                                 "absorption",
                                                                 "PPE assembly",
                                                                 "preconditioner set-up",
                                                                 "Krylov solve",
                                                                 "correction",
                                                                 "spray/surface layer",
                                                                 "output",
                                                                 "migration/halo build",
                                                                 "halo update"};

    void add(phase p, double seconds) { seconds_[p] += seconds; }
    double seconds(phase p) const { return seconds_[p]; }

    //- Time the enclosing scope into one phase
    class scope
    {
    public:
        scope(phaseTimers& t, phase p) : timers_(t), phase_(p), start_(std::chrono::steady_clock::now()) {}
        ~scope()
        {
            timers_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
        }

    private:
        phaseTimers& timers_;
        phase phase_;
        std::chrono::steady_clock::time_point start_;
    };

    //- Table of seconds and microseconds per particle-step of each phase
    void report(std::ostream& os, long steps, std::size_t particles) const;

    //- Each phase's largest time over the ranks of comm (collective; itself in a serial run)
    phaseTimers largestOver(const parallel::communicator& comm) const;

private:
    std::array<double, nPhases> seconds_{};
};

} // namespace mps
