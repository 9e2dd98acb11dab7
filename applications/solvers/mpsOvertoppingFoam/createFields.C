#include "mpsSolver.H"

#include "io/dictionary.H"
#include "io/readPhysicalProperties.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

using namespace mps;

mpsSolver::mpsSolver(const std::filesystem::path& caseDir, bool parallel) : caseDir_(caseDir)
{
    std::cout << "Create time\n\n";
    control_ = timeControl::read(caseDir_);
    controlDictStamp_ = std::filesystem::last_write_time(caseDir_ / "system/controlDict");
    props_ = readPhysicalProperties(caseDir_);

    // The starting state: 0/ or any written time, as startFrom says.
    const auto times = listTimeDirectories(caseDir_);
    const timeDirectory* start = nullptr;
    if (control_.startFrom == timeControl::startFromType::latestTime)
    {
        if (times.empty())
            throw inputError((caseDir_ / "0/particles.vtp").string()
                             + ": no time directory with particles.vtp to start from (run mpsParticleGen first)");
        start = &times.back();
    }
    else
    {
        for (const auto& t : times)
        {
            if (std::abs(t.value - control_.startTime) <= 1e-12 * std::max(1.0, std::abs(t.value))) start = &t;
        }
        if (!start)
            throw inputError(
                (caseDir_ / timeName(control_.startTime, control_.timePrecision) / "particles.vtp").string()
                + ": no particles for startTime " + timeName(control_.startTime, control_.timePrecision)
                + " (run mpsParticleGen to make 0/, or set startFrom latestTime)");
    }
    particles_ = readParticleFile(caseDir_ / start->name / start->particleFile, info_, &pieceSizes_);
    const timeState state = readTimeState(caseDir_, *start);
    time_ = state.value;
    index_ = startIndex_ = state.index;
    unfittedDeltaT_ = state.deltaT > 0.0 ? state.deltaT : control_.deltaT;
    deltaT_ = unfittedDeltaT_;
    // Water at rest starts accelerating with g.
    maxAcceleration_ = state.maxAcceleration > 0.0 ? state.maxAcceleration : props_.g.norm();
    writtenTimes_.push_back(start->name);
    std::cout << "Starting from time " << start->name << " (" << particles_.size()
              << " particles: " << particles_.count(particleType::fluid) << " fluid, "
              << particles_.count(particleType::wall) << " wall, " << particles_.count(particleType::dummy)
              << " dummy)\n";
    if (parallel)
    {
        decomposition_ = parallel::decomposeParDict::read(caseDir_, comm().size());
        parallel_ = comm().parallel();
        std::cout << "Parallel run on " << comm().size() << " ranks (system/decomposeParDict: " << decomposition_.method
                  << ", maxImbalance " << decomposition_.maxImbalance << ")\n";
    }

    // Method.
    const dictionary schemes = dictionary::read(caseDir_, "system/mpsSchemes");
    std::cout << schemes.presetReport();
    disc_ = kernel::discretisation::read(schemes, info_.particleSpacing);
    laplacian_ = laplacianModel::New(schemes, disc_);
    const dictionary fs = schemes.subDictOrEmpty("freeSurface");
    freeSurface_ = freeSurface::freeSurfaceCriterion::New(fs, disc_.l0);
    spray_ = freeSurface::sprayCriterion::New(fs, disc_.l0);
    fs.checkUnknownKeys();
    surfaceTension_ = surfaceTensionModel::New(schemes, {props_.sigma, disc_.l0, freeSurface_->hasOwnLayer()});
    // The fields the models compute; fields of the starting file that no model computes are dropped.
    freeSurface_->addFields(particles_);
    if (spray_) spray_->addFields(particles_);
    if (surfaceTension_) surfaceTension_->addFields(particles_);
    particles_.fields.dropUnclaimed();
    regularisation_ = particleRegularisation::New(schemes, disc_.l0);
    velocityFilter_ = velocityFilter::New(schemes, disc_);
    statistics_.filtered = velocityFilter_ != nullptr;
    projection_ = std::make_unique<pressure::projection>(
        schemes, disc_, *laplacian_, *freeSurface_,
        std::make_unique<pressure::pressureSolver>(dictionary::read(caseDir_, "system/mpsSolution")), props_.rho);
    const dictionary domain = schemes.subDictOrEmpty("domain");
    removeLeavingParticles_ = domain.getChoice("leaving", {"stop", "remove"}, "stop") == "remove";
    domain.checkUnknownKeys();
    const dictionary search = schemes.subDictOrEmpty("neighbourSearch");
    skin_ = search.getOrDefault<double>("skin", 0.3) * disc_.l0;
    if (!(skin_ >= 0.0 && skin_ <= disc_.l0 * 2.0))
        search.fail("skin", "keyword 'skin': expected a value in [0, 2] [l0]");
    sortInterval_ = search.getOrDefault<int>("sortInterval", 20);
    if (sortInterval_ < 1) search.fail("sortInterval", "keyword 'sortInterval': expected a number of steps >= 1");
    search.checkUnknownKeys();
    schemes.checkUnknownKeys();

    // Waves: only in cases that have constant/waveProperties.
    if (std::filesystem::exists(caseDir_ / "constant/waveProperties"))
    {
        const dictionary waves = dictionary::read(caseDir_, "constant/waveProperties");
        waveMaker_ = waveMaker::New(
            waves, {caseDir_, particles_, time_, props_.g.norm(), disc_.l0, start->name, control_.endTime});
        absorption_ = absorption::New(waves);
        if (absorption_ && time_ == 0.0)
        {
            // Where the water is at the start, for a zone the geometry contradicts
            scalar first = std::numeric_limits<scalar>::max(), last = -first;
            for (std::size_t i = 0; i < particles_.owned(); ++i)
            {
                if (particles_.type[i] != particleType::fluid) continue;
                first = std::min(first, particles_.position[i].x());
                last = std::max(last, particles_.position[i].x());
            }
            absorption_->checkAgainstTheWater(-comm().max(-first), comm().max(last));
        }
        waves.checkUnknownKeys();
        if (waveMaker_) waveMaker_->move(particles_, time_);
        // Rank 0 writes the wave maker's files
        activeAbsorption* absorber = paddleAbsorber();
        if (absorber && comm().master())
            absorber->openLog(caseDir_ / "postProcessing/waveMaker" / start->name / "absorption.dat");
        // An irregular sea's components, for mpsWaveAnalysis to draw the target spectrum
        if (waveMaker_ && waveMaker_->sea() && comm().master())
            waveMaker_->sea()->writeComponents(caseDir_ / "postProcessing/waveMaker/targetSpectrum.dat");
    }

    checkFixedDeltaT(control_);
    checkWriteFields(control_);

    // Function objects, continuing their history on a restart.
    const functionObjectContext context{caseDir_,   start->name, disc_.l0, disc_.reGradient, disc_.numberDensity.n0,
                                        props_.rho, props_.g,    comm(),   info_.domainMin,  info_.domainMax};
    functionObjects_ = functionObject::New(dictionary::read(caseDir_, "system/controlDict"), context);
    // Every run logs its incompressibility error, unless the case has its own entry of that name.
    if (std::none_of(functionObjects_.begin(), functionObjects_.end(),
                     [](const auto& f) { return f->name() == "incompressibility"; }))
    {
        const dictionary entry = dictionary::parse("type: incompressibility\n", "incompressibility (default)");
        functionObjects_.push_back(
            functionObject::table::New("incompressibility", entry, "type", "incompressibility", entry, context));
    }
    if (!functionObjects_.empty() && std::filesystem::exists(caseDir_ / start->name / "uniform/functionObjects"))
    {
        const dictionary history = dictionary::read(caseDir_, start->name + "/uniform/functionObjects");
        for (auto& f : functionObjects_)
        {
            if (history.found(f->name())) f->restoreState(history.subDict(f->name()));
        }
    }
    if (parallel_)
    {
        checkDistributable();
        projection_->setDistribution(&distribution_);
        if (regularisation_) regularisation_->setDistribution(&distribution_);
        if (surfaceTension_) surfaceTension_->setDistribution(&distribution_);
        if (velocityFilter_) velocityFilter_->setDistribution(&distribution_);
        if (waveMaker_) waveMaker_->setCommunicator(comm());
        // Every rank has read all the particles (of one file, or of the pieces of a parallel run on
        // any number of ranks) and built the models from them alike; now each keeps a block of
        // them, and the first step's lists partition them by space (Zoltan2) and send each to its
        // sub-domain. The block is the rank's own piece when as many ranks wrote the time: the
        // partition is then the one the run that wrote it made next (writeFields), to the bit.
        const std::size_t n = particles_.size(), rank = comm().rank(), ranks = comm().size();
        std::size_t first = n * rank / ranks, last = n * (rank + 1) / ranks;
        if (pieceSizes_.size() == ranks)
        {
            first = 0;
            for (std::size_t k = 0; k < rank; ++k) first += pieceSizes_[k];
            last = first + pieceSizes_[rank];
        }
        std::vector<std::int32_t> block;
        for (std::size_t i = first; i < last; ++i) block.push_back(std::int32_t(i));
        particles_.permute(block);
    }
    distribution_.ownAll(particles_);
    for (auto& f : functionObjects_) f->execute(particles_, time_, 0.0);

    std::cout << "l0 = " << disc_.l0 << " m; radii [l0]: numberDensity " << disc_.reNumberDensity / disc_.l0
              << ", gradient " << disc_.reGradient / disc_.l0 << ", laplacian " << disc_.reLaplacian / disc_.l0
              << "\nn0 = " << disc_.numberDensity.n0 << " (numberDensity), " << disc_.gradient.n0 << " (gradient), "
              << disc_.laplacian.n0 << " (laplacian); lambda = " << disc_.laplacian.lambda / (disc_.l0 * disc_.l0)
              << " l0^2\n"
              << "Free surface: " << freeSurface_->description()
              << (spray_ ? "; spray by " + spray_->description() : std::string()) << "\n"
              << "Wave maker: " << (waveMaker_ ? waveMaker_->description() : std::string("none"))
              << "\nAbsorption: " << (absorption_ ? absorption_->description() : std::string("none"))
              << "\nFunction objects:";
    for (const auto& f : functionObjects_)
        std::cout << " " << f->name() << " (" << f->file().lexically_relative(caseDir_).string() << ")";
    std::cout << (functionObjects_.empty() ? " none\n" : "\n")
              << "Surface tension: " << (surfaceTension_ ? surfaceTension_->description() : std::string("none")) << "\n"
              << "Pressure step: on the "
              << (projection_->onPredictedPositions() ? "predicted positions r* = r + dt u*"
                                                      : "start-of-step positions r^n (r = r^n + dt u after it)")
              << "\nPressure solver: " << projection_->solver().description() << ", tolerance "
              << projection_->solver().tolerance() << "\n\n";
}

void mpsSolver::checkDistributable() const
{
    // Each model says whether it has been written and tested for a run over several ranks
    // (distributed(): its halo exchanges and reductions, checked against a serial run).
    auto refuse = [&](const std::string& file, const std::string& what)
    {
        throw inputError(file + ": " + what + " is not available in a run over several ranks (-parallel) yet; run "
                         + "the case without -parallel and mpirun");
    };
    if (!laplacian_->distributed()) refuse("system/mpsSchemes", "the " + laplacian_->description() + " Laplacian");
    if (regularisation_ && !regularisation_->distributed())
        refuse("system/mpsSchemes", "the regularisation " + regularisation_->description());
    if (velocityFilter_ && !velocityFilter_->distributed())
        refuse("system/mpsSchemes", "the velocity filter " + velocityFilter_->description());
    if (surfaceTension_ && !surfaceTension_->distributed())
        refuse("system/mpsSchemes", "the surface-tension model " + surfaceTension_->description());
    if (const std::string what = projection_->notDistributable(); !what.empty()) refuse("system/mpsSchemes", what);
    for (const auto& f : functionObjects_)
        if (!f->distributed()) refuse("system/controlDict", "the function object '" + f->name() + "'");
}
