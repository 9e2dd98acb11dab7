#include "io/timeDirectories.H"

#include "io/dictionary.H"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace mps
{

std::string timeName(scalar t, int precision)
{
    // Round-off below the printed precision must not create a new name ("-1e-17" -> "0").
    if (std::abs(t) < std::pow(10.0, -precision - 3))
    {
        t = 0.0;
    }
    std::ostringstream s;
    s << std::setprecision(precision) << t;
    return s.str();
}

std::vector<timeDirectory> listTimeDirectories(const fs::path& caseDir)
{
    std::vector<timeDirectory> result;
    if (!fs::is_directory(caseDir))
    {
        return result;
    }
    for (const auto& entry : fs::directory_iterator(caseDir))
    {
        if (!entry.is_directory())
        {
            continue;
        }
        const std::string name = entry.path().filename().string();
        double value = 0.0;
        const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (ec != std::errc() || end != name.data() + name.size()) continue;
        for (const char* file : {"particles.vtp", "particles.pvtp"})
        {
            if (fs::exists(entry.path() / file))
            {
                result.push_back({value, name, file});
                break;
            }
        }
    }
    std::sort(result.begin(), result.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    return result;
}

namespace
{

//- uniform/: what a restart needs besides the particles
void writeUniform(const fs::path& tmp, const std::string& name, const timeState& state)
{
    {
        std::ofstream out(tmp / "uniform" / "time");
        out << std::setprecision(17) << "# written by mpsOvertoppingFoam: the state a restart needs\n"
            << "value: " << state.value << "\n"
            << "name: \"" << name << "\"\n"
            << "index: " << state.index << "\n"
            << "deltaT: " << state.deltaT << "\n"
            << "maxAcceleration: " << state.maxAcceleration << "\n";
        if (!out)
        {
            throw std::runtime_error("cannot write " + (tmp / "uniform" / "time").string());
        }
    }
    if (!state.functionObjects.empty())
    {
        std::ofstream out(tmp / "uniform" / "functionObjects");
        out << "# written by mpsOvertoppingFoam: the history of the function objects, for a restart\n"
            << state.functionObjects;
        if (!out)
        {
            throw std::runtime_error("cannot write " + (tmp / "uniform" / "functionObjects").string());
        }
    }
    if (!state.waveMaker.empty())
    {
        std::ofstream out(tmp / "uniform" / "waveMaker");
        out << "# written by mpsOvertoppingFoam: the state of the wave maker, for a restart\n" << state.waveMaker;
        if (!out) throw std::runtime_error("cannot write " + (tmp / "uniform" / "waveMaker").string());
    }
}

} // namespace

void writeTimeDirectory(const fs::path& caseDir, const std::string& name, const particles& p,
                        const particleFileInfo& info, const timeState& state,
                        const std::vector<std::string>* optionalFields, const parallel::communicator& comm,
                        std::size_t owned)
{
    const fs::path tmp = caseDir / ("." + name + ".writing");
    // Over several ranks an error on one (a full disk) must stop all of them: each stage ends by
    // telling the others (communicator::firstError), and all throw the same message.
    auto stage = [&](bool mine, auto&& write)
    {
        std::string error;
        if (mine)
        {
            try
            {
                write();
            }
            catch (const std::exception& e)
            {
                error = e.what();
            }
        }
        if (const std::string first = comm.firstError(error); !first.empty())
        {
            if (comm.parallel()) throw parallel::collectiveError(first);
            throw std::runtime_error(first);
        }
    };
    stage(comm.master(),
          [&]
          {
              fs::remove_all(tmp);
              fs::create_directories(tmp / "uniform");
          });
    if (comm.parallel())
    {
        // Each rank its piece, then (all written) rank 0 the summary; a rank that fails stops all
        // of them at the stage's end, without a collective call left waiting.
        stage(true, [&] { writeParticlePiece(tmp / "particles.pvtp", p, owned, info, comm.rank(), optionalFields); });
        stage(comm.master(),
              [&] { writeParticleSummary(tmp / "particles.pvtp", p, info, comm.size(), optionalFields); });
    }
    stage(comm.master(),
          [&]
          {
              if (!comm.parallel()) writeParticleFile(tmp / "particles.vtp", p, info, optionalFields);
              writeUniform(tmp, name, state);
              const fs::path target = caseDir / name;
              if (fs::exists(target))
              {
                  // Move the old one aside first: rename() cannot replace a non-empty directory.
                  const fs::path old = caseDir / ("." + name + ".old");
                  fs::remove_all(old);
                  fs::rename(target, old);
                  fs::rename(tmp, target);
                  fs::remove_all(old);
              }
              else
              {
                  fs::rename(tmp, target);
              }
          });
}

timeState readTimeState(const fs::path& caseDir, const timeDirectory& dir)
{
    timeState state;
    state.value = dir.value;
    const std::string rel = dir.name + "/uniform/time";
    if (!fs::exists(caseDir / rel))
    {
        return state;
    }
    const dictionary d = dictionary::read(caseDir, rel);
    state.value = d.get<double>("value");
    state.index = d.getOrDefault<long>("index", 0);
    state.deltaT = d.getOrDefault<double>("deltaT", 0.0);
    state.maxAcceleration = d.getOrDefault<double>("maxAcceleration", 0.0);
    d.getOrDefault<std::string>("name", dir.name);
    d.checkUnknownKeys();
    return state;
}

void writeTimeSeries(const fs::path& caseDir)
{
    const fs::path tmp = caseDir / ".particles.pvd.writing";
    {
        std::ofstream out(tmp);
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
            << "  <Collection>\n";
        out << std::setprecision(12);
        for (const auto& t : listTimeDirectories(caseDir))
        {
            out << "    <DataSet timestep=\"" << t.value << "\" part=\"0\" file=\"" << t.name << "/" << t.particleFile
                << "\"/>\n";
        }
        out << "  </Collection>\n</VTKFile>\n";
        if (!out)
        {
            throw std::runtime_error("cannot write " + tmp.string());
        }
    }
    fs::rename(tmp, caseDir / "particles.pvd");
}

void removeTimeDirectory(const fs::path& caseDir, const std::string& name) { fs::remove_all(caseDir / name); }

} // namespace mps
