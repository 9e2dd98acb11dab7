#include "functionObjects/functionObject/functionObject.H"

#include "io/dictionary.H"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace mps
{

functionObject::functionObject(const std::string& name, const dictionary& d) : name_(name)
{
    const std::string control = d.getChoice("writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "timeStep");
    runTimeControl_ = control != "timeStep";
    if (runTimeControl_)
    {
        interval_ = d.getOrDefault<double>("writeInterval", 0.0);
        if (!(interval_ >= 0.0 && std::isfinite(interval_)))
            d.fail("writeInterval", "keyword 'writeInterval': expected a time >= 0 [s] (0: every step)");
    }
    else
    {
        const long steps = d.getOrDefault<long>("writeInterval", 1);
        if (steps < 1) d.fail("writeInterval", "keyword 'writeInterval': expected a number of steps >= 1");
        interval_ = scalar(steps);
    }
}

std::vector<std::unique_ptr<functionObject>> functionObject::New(const dictionary& controlDict,
                                                                 const functionObjectContext& context)
{
    std::vector<std::unique_ptr<functionObject>> list;
    const dictionary functions = controlDict.subDictOrEmpty("functions");
    for (const std::string& name : functions.keys())
    {
        const dictionary d = functions.subDict(name);
        list.push_back(table::New(d.get<std::string>("type"), d, "type", name, d, context));
        d.checkUnknownKeys();
    }
    return list;
}

void functionObject::openFile(const functionObjectContext& context, const std::string& fileName,
                              const std::string& header)
{
    const std::filesystem::path dir = context.caseDir / "postProcessing" / name_ / context.startTimeName;
    path_ = dir / (fileName + ".dat");
    comm_ = context.comm;
    logging_ = true;
    if (!comm_.master()) return;
    std::filesystem::create_directories(dir);
    out_.open(path_);
    if (!out_) throw std::runtime_error("cannot write " + path_.string());
    out_ << header;
    out_ << std::setprecision(10);
}

bool functionObject::due(scalar time)
{
    if (!runTimeControl_) return steps_++ % long(interval_) == 0;
    if (interval_ <= 0.0 || time >= nextTime_ - 1e-9 * interval_)
    {
        if (interval_ > 0.0) nextTime_ = (std::floor(time / interval_ + 1e-9) + 1.0) * interval_;
        return true;
    }
    return false;
}

void functionObject::execute(particles& p, scalar time, scalar dt)
{
    update(p, time, dt);
    if (logging_ && due(time))
    {
        if (!comm_.parallel())
        {
            out_ << time;
            writeRow(out_, p, time);
            out_ << "\n" << std::flush;
            return;
        }
        std::ostringstream row;
        row << std::setprecision(10);
        writeRow(row, p, time);
        if (comm_.master()) out_ << time << row.str() << "\n" << std::flush;
    }
}

std::string functionObjectContext::outsideDomain(const vector& x, bool alongXOnly) const
{
    const bool outside = alongXOnly ? (x.x() < domainMin.x() || x.x() > domainMax.x())
                                    : ((x.array() < domainMin.array()).any() || (x.array() > domainMax.array()).any());
    if (!outside) return "";
    std::ostringstream s;
    if (alongXOnly)
        s << "x = " << x.x() << " m is outside the domain, which spans x = " << domainMin.x() << " to " << domainMax.x()
          << " m (system/particleDict)";
    else
        s << "(" << x.x() << " " << x.y() << ") m is outside the domain box (" << domainMin.x() << " " << domainMin.y()
          << ") - (" << domainMax.x() << " " << domainMax.y() << ") m (system/particleDict)";
    return s.str();
}

std::int32_t functionObject::wallRegion(const particles& p, const std::string& name, const std::string& location)
{
    const std::int32_t region = p.regionIndex(name);
    bool isWall = false;
    for (std::size_t i = 0; i < p.size() && region >= 0 && !isWall; ++i)
        isWall = p.type[i] == particleType::wall && p.region[i] == region;
    if (!isWall)
        throw inputError(location + ": keyword 'wall': '" + name
                         + "' is not a wall region of the particles (system/particleDict); the regions are:"
                         + p.regionList());
    return region;
}

} // namespace mps
