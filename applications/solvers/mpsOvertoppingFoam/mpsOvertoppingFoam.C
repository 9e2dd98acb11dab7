/*---------------------------------------------------------------------------*\
Application
    mpsOvertoppingFoam

Description
    Transient solver for free-surface flow by the MPS method (Koshizuka & Oka
    1996), aimed at breaking waves and wave overtopping. Reads a case
    directory, writes time directories of VTK particle files and
    particles.pvd for ParaView.

Usage
    mpsOvertoppingFoam [-case DIR] [-parallel] [-listModels] [-help]
    mpirun -np N mpsOvertoppingFoam -parallel [-case DIR]
\*---------------------------------------------------------------------------*/
#include "mpsSolver.H"

#include "core/memoryUsage.H"
#include "io/dictionary.H"
#include "io/runTimeSelectionTable.H"
#include "parallel/communicator.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

using namespace mps;

namespace
{

void usage(std::ostream& os)
{
    os << "Usage: mpsOvertoppingFoam [OPTIONS]\n"
          "options:\n"
          "  -case <dir>   case directory (default: the current directory)\n"
          "  -parallel     run over the MPI ranks of mpirun -np N, the particles split by space\n"
          "                (system/decomposeParDict: numberOfSubdomains N, method rcb | multiJagged)\n"
          "  -listModels   print the models of every family that a case can choose by name, and exit\n"
          "  -help         print this usage and exit\n\n"
          "Reads system/{controlDict,mpsSchemes,mpsSolution}, constant/{transportProperties,g}\n"
          "and the particles of the start time (0/particles.vtp from mpsParticleGen).\n";
}

void listModels(std::ostream& os)
{
    std::vector<modelFamily> families = modelFamilies();
    std::sort(families.begin(), families.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    std::vector<std::string> notes;
    for (const modelFamily& family : families)
    {
        os << family.name << ":";
        const auto experimental = family.experimental();
        for (const std::string& name : family.names())
        {
            const auto note = experimental.find(name);
            os << " " << name << (note != experimental.end() ? "*" : "");
            if (note != experimental.end()) notes.push_back("  " + name + " (" + family.name + "): " + note->second);
        }
        os << "\n";
    }
    if (!notes.empty()) os << "\n* experimental, not for production runs yet:\n";
    for (const std::string& note : notes) os << note << "\n";
}

//- An error message in one write after the log so far, so that mpirun, which forwards each rank's
//  stdout and stderr separately, cannot cut it with lines of the log
void sayError(const std::string& message)
{
    std::cout << std::flush;
    std::cerr << message << std::flush;
}

double elapsed(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

//- A wall-clock duration as "1 h 05 min", "4 min 10 s" or "35 s"
std::string duration(double seconds)
{
    const long s = std::lround(seconds);
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
    else if (s >= 60)
        std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ld s", s);
    return text;
}

//- How far the run is and when it ends, at the rate of simulated time to wall time so far:
//  "  (37 % of the run, about 4 min 10 s to go: ends about 06:52)"
std::string progress(scalar startTime, scalar time, scalar endTime, double wallSeconds)
{
    if (!(endTime > startTime) || !(time > startTime) || !(wallSeconds > 0.0)) return "";
    const double done = std::clamp(double((time - startTime) / (endTime - startTime)), 0.0, 1.0);
    const double toGo = wallSeconds * (1.0 - done) / done;
    const std::time_t end = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now()
                                                                 + std::chrono::seconds(std::lround(toGo)));
    char clock[32];
    std::strftime(clock, sizeof clock, toGo < 12 * 3600 ? "%H:%M" : "%a %d %b %H:%M", std::localtime(&end));
    std::ostringstream s;
    s << "  (" << std::lround(100.0 * done) << " % of the run, about " << duration(toGo) << " to go: ends about "
      << clock << ")";
    return s.str();
}

} // namespace

void mpsSolver::rereadControlDict()
{
    if (!control_.runTimeModifiable) return;
    // Over several ranks rank 0 looks at the file and sends its text: every rank takes the same
    // settings at the same step (the step's end, the write times and the checks are collective).
    std::string text;
    bool changed = false;
    if (comm().master())
    {
        const auto stamp = std::filesystem::last_write_time(caseDir_ / "system/controlDict");
        changed = stamp != controlDictStamp_;
        controlDictStamp_ = stamp;
        if (changed)
        {
            std::ifstream in(caseDir_ / "system/controlDict");
            text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
    }
    if (comm().parallel())
    {
        changed = comm().any(changed);
        if (changed) comm().broadcast(text);
    }
    if (!changed) return;
    try
    {
        const timeControl changedControl = timeControl::read(dictionary::parse(text, "system/controlDict"));
        checkFixedDeltaT(changedControl);
        checkWriteFields(changedControl);
        control_ = changedControl;
        std::cout << "Re-read system/controlDict\n";
    }
    catch (const inputError& e)
    {
        // A half-edited file must not stop a long run: keep the old settings.
        std::cout << "--> system/controlDict not re-read: " << e.what() << "\n";
    }
}

stepRollback::state mpsSolver::currentState() const
{
    stepRollback::state s{particles_, time_, index_, unfittedDeltaT_, maxAcceleration_, {}};
    if (const activeAbsorption* a = paddleAbsorber()) s.paddleCorrection = a->current();
    return s;
}

void mpsSolver::restore(const stepRollback::state& s)
{
    particles_ = s.particles;
    time_ = s.time;
    index_ = s.index;
    unfittedDeltaT_ = s.unfittedDeltaT;
    maxAcceleration_ = s.maxAcceleration;
    if (activeAbsorption* a = paddleAbsorber()) a->restore(s.paddleCorrection);
}

int mpsSolver::run()
{
    const auto wallStart = std::chrono::steady_clock::now();
    const double cpuStart = double(std::clock()) / CLOCKS_PER_SEC;
    const scalar startTime = time_;
    // A fresh start sorts; a restart keeps the order it was written in, which is the order an
    // uninterrupted run has at that step, so that the two go on identically.
    updateNeighbours(index_ == 0, true);
    std::cout << "Starting time loop\n\n";
    bool stop = control_.reachedEnd(time_);
    while (!stop)
    {
        const activeAbsorption* absorber = paddleAbsorber();
        rollback_.keep(particles_, time_, index_, unfittedDeltaT_, maxAcceleration_,
                       absorber ? &absorber->current() : nullptr, index_ == startIndex_);

        // A step that broke the acceleration limit it sets for itself (an impact, a particle shot
        // out of a thin sheet) is repeated with the shorter deltaT that limit gives.
        constexpr int maxAttempts = 8;
        for (int attempt = 1;; ++attempt)
        {
            setDeltaT();
            scalar coSum = 0.0, coMax = 0.0;
            std::size_t nFluid = 0;
            for (std::size_t i = 0; i < particles_.owned(); ++i)
            {
                if (particles_.type[i] != particleType::fluid) continue;
                const scalar co = particles_.velocity[i].norm() * deltaT_ / disc_.l0;
                coSum += co;
                coMax = std::max(coMax, co);
                ++nFluid;
            }
            // Over the ranks (nothing to do on one)
            std::vector<double> sums{coSum, double(nFluid)};
            comm().sum(sums);
            coSum = sums[0];
            nFluid = std::size_t(sums[1]);
            coMax = comm().max(coMax);
            time_ += deltaT_;
            ++index_;
            std::cout << "Courant Number mean: " << (nFluid ? coSum / nFluid : 0.0) << " max: " << coMax << "\n"
                      << "deltaT = " << deltaT_ << "  (" << deltaTLimit_ << ")\n"
                      << "Time = " << timeName(time_, control_.timePrecision) << "\n\n";

            try
            {
                updateNeighbours(index_ % sortInterval_ == 0, true);
                surfaceTensionForce();
                predictor();
                if (neighboursOutdated()) updateNeighbours(false);
                pressureCorrector();
                measureAcceleration();
                if (tooStiff())
                {
                    std::ostringstream s;
                    s << "particle " << fastestAccelerated_ << " (fluid) was accelerated by " << maxAcceleration_
                      << " m/s^2 in the step to time " << time_ << " s, which limits deltaT to "
                      << accelerationLimit(control_, maxAcceleration_) << " s, not " << deltaT_
                      << " s (maxAccelerationNumber " << control_.maxAccelerationNumber << ")";
                    if (attempt == maxAttempts)
                        throw blowUp(s.str() + "; the step was repeated " + std::to_string(maxAttempts - 1)
                                     + " times with a shorter deltaT and still broke the limit");
                    std::cout << "--> step repeated with a shorter deltaT: " << s.str() << "\n\n";
                    ++statistics_.rejectedSteps;
                    // The repeated step takes its shorter deltaT from the acceleration this one measured.
                    const scalar measured = maxAcceleration_;
                    restore(rollback_.saved());
                    maxAcceleration_ = measured;
                    continue;
                }
                if (checkParticles() > 0) updateNeighbours(false);
            }
            catch (const blowUp& e)
            {
                // Over several ranks every rank has the same diagnosis (the checks are collective)
                writeLastGoodState();
                if (comm().master())
                    sayError("\n--> FOAM FATAL ERROR: " + std::string(e.what()) + "\n    last good state: time "
                             + timeName(rollback_.saved().time, control_.timePrecision) + "\n");
                std::cout << "\nStopped with a diagnosis at time " << time_ << " (see stderr)\n";
                return 2;
            }
            break;
        }
        if (index_ == startIndex_ + 1) statistics_.firstStepDone();
        // Counted once the step is kept, not for the attempts repeated with a shorter deltaT.
        statistics_.regularisationEnergy += stepRegularisationEnergy_;
        statistics_.filterEnergy += stepFilterEnergy_;

        for (auto& f : functionObjects_) f->execute(particles_, time_, deltaT_);
        if (waveMaker_) waveMaker_->writeLog();
        rereadControlDict();
        const timeControl::stepEnd end = control_.afterStep(time_, deltaT_, index_);
        if (end.write) writeFields();
        stop = end.stop;
        const double wall = elapsed(wallStart);
        std::cout << "ExecutionTime = " << double(std::clock()) / CLOCKS_PER_SEC - cpuStart
                  << " s  ClockTime = " << std::round(wall) << " s"
                  << (control_.stopAt == timeControl::stopAtType::endTime && !stop
                          ? progress(startTime, time_, control_.endTime, wall)
                          : "")
                  << "\n\n";
    }

    std::cout << "End\n\n";
    const auto total = static_cast<std::size_t>(comm().sum(static_cast<std::int64_t>(particles_.owned())));
    const auto fluid =
        static_cast<std::size_t>(comm().sum(static_cast<std::int64_t>(particles_.count(particleType::fluid))));
    if (parallel_)
    {
        // The halo at the end, for the model of communication against sub-domain size (doc/parallel.md)
        const std::int64_t mine = static_cast<std::int64_t>(particles_.owned());
        const std::int64_t copies = static_cast<std::int64_t>(particles_.halo);
        const double share = mine > 0 ? double(copies) / double(mine) : 0.0;
        std::cout << "Ranks: " << comm().size() << "; partitioned " << statistics_.partitions
                  << " times; halo copies at the end: " << comm().sum(copies) << " over all ranks, the largest "
                  << comm().max(share) << " of a rank's own particles; phase times are the largest of the ranks'\n";
    }
    for (const auto& f : functionObjects_)
        if (const std::string line = f->summary(); !line.empty()) std::cout << line << "\n";
    statistics_.report(std::cout, index_ - startIndex_, time_ - startTime, total, fluid, elapsed(wallStart),
                       projection_->solves(), timers_.largestOver(comm()));
    return 0;
}

int main(int argc, char* argv[])
{
    std::filesystem::path caseDir = ".";
    bool parallel = false;
    for (int a = 1; a < argc; ++a)
    {
        const std::string arg = argv[a];
        if (arg == "-help" || arg == "--help")
        {
            usage(std::cout);
            return 0;
        }
        else if (arg == "-listModels")
        {
            listModels(std::cout);
            return 0;
        }
        else if (arg == "-case" && a + 1 < argc)
        {
            caseDir = argv[++a];
        }
        else if (arg == "-parallel")
        {
            parallel = true;
        }
        else
        {
            std::cerr << "mpsOvertoppingFoam: unknown option or missing value: '" << arg << "'\n\n";
            usage(std::cerr);
            return 1;
        }
    }
    if (!std::filesystem::is_directory(caseDir))
    {
        std::cerr << "mpsOvertoppingFoam: case directory '" << caseDir.string() << "' does not exist\n";
        return 1;
    }

    retainFreedMemory();
    pressure::parallelSession mpi(argc, argv);
    const parallel::communicator world = parallel::communicator::world();
    if (world.parallel() && !parallel)
    {
        if (world.master())
            std::cerr << "mpsOvertoppingFoam: started on " << world.size()
                      << " MPI ranks without -parallel: each rank would run the whole case over the same files; "
                         "add -parallel (and system/decomposeParDict), or run it without mpirun\n";
        return 1;
    }
    // The log is rank 0's (the figures in it are the run's, reduced over the ranks)
    if (!world.master()) std::cout.setstate(std::ios::failbit);
    try
    {
        std::cout << "mpsOvertoppingFoam: MPS solver for free-surface flow and wave overtopping\n"
                  << "Case   : " << caseDir.string() << "\n\n";
        mpsSolver solver(caseDir, parallel);
        return solver.run();
    }
    catch (const inputError& e)
    {
        // Every rank reads the same files and meets the same error: rank 0 says it.
        if (world.master()) sayError("\n--> FOAM FATAL IO ERROR:\n" + std::string(e.what()) + "\n");
        return 1;
    }
    catch (const parallel::collectiveError& e)
    {
        // Every rank has it (communicator::firstError): rank 0 says it, and all stop.
        if (world.master()) sayError("\n--> FOAM FATAL ERROR:\n" + std::string(e.what()) + "\n");
        return 1;
    }
    catch (const std::exception& e)
    {
        // Possibly on this rank alone, whose partners would wait for it: it says so and stops all.
        sayError("\n--> FOAM FATAL ERROR" + (world.parallel() ? " on rank " + std::to_string(world.rank()) : "") + ":\n"
                 + e.what() + "\n");
        if (world.parallel()) world.abort(1);
        return 1;
    }
}
