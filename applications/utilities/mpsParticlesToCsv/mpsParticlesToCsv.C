/*---------------------------------------------------------------------------*\
Application
    mpsParticlesToCsv

Description
    Writes the particles of one time directory as CSV (one row per particle,
    every field the file holds), for plotting and spreadsheets.

Usage
    mpsParticlesToCsv [-case DIR] -time NAME [-output FILE]
\*---------------------------------------------------------------------------*/
#include "io/dictionary.H"
#include "io/particleFile.H"

#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace mps;

namespace
{

//- The header and the cells of the CSV columns of a particle file's fields
struct csvColumns : fieldVisitor
{
    std::vector<std::string> header;
    std::vector<std::function<std::string(std::size_t)>> cells;

    template <class T> void integers(const std::string& name, const std::vector<T>& v)
    {
        header.push_back(name);
        cells.push_back([&v](std::size_t i) { return std::to_string(static_cast<long long>(v[i])); });
    }
    void visit(const std::string& name, const fieldOptions&, const std::vector<std::uint8_t>& v) override
    {
        integers(name, v);
    }
    void visit(const std::string& name, const fieldOptions&, const std::vector<std::int32_t>& v) override
    {
        integers(name, v);
    }
    void visit(const std::string& name, const fieldOptions&, const std::vector<std::int64_t>& v) override
    {
        integers(name, v);
    }
    void visit(const std::string& name, const fieldOptions&, const std::vector<scalar>& v) override
    {
        header.push_back(name);
        cells.push_back([&v](std::size_t i) { return number(v[i]); });
    }
    void visit(const std::string& name, const fieldOptions&, const std::vector<vector>& v) override
    {
        const char* axis[] = {"_x", "_y", "_z"};
        for (int d = 0; d < nDim; ++d)
        {
            header.push_back(name + axis[d]);
            cells.push_back([&v, d](std::size_t i) { return number(v[i][d]); });
        }
    }
    static std::string number(scalar x)
    {
        std::ostringstream s;
        s << std::setprecision(17) << x;
        return s.str();
    }
};

} // namespace

int main(int argc, char* argv[])
{
    std::filesystem::path caseDir = ".";
    std::string time, output;
    for (int a = 1; a < argc; ++a)
    {
        const std::string arg = argv[a];
        if (arg == "-help")
        {
            std::cout << "Usage: mpsParticlesToCsv [-case DIR] -time NAME [-output FILE]\n"
                         "  writes DIR/NAME/particles.vtp (or .pvtp) as CSV (default: DIR/NAME/particles.csv)\n";
            return 0;
        }
        if (arg == "-case" && a + 1 < argc)
            caseDir = argv[++a];
        else if (arg == "-time" && a + 1 < argc)
            time = argv[++a];
        else if (arg == "-output" && a + 1 < argc)
            output = argv[++a];
        else
        {
            std::cerr << "mpsParticlesToCsv: unknown option or missing value: '" << arg << "' (see -help)\n";
            return 1;
        }
    }
    if (time.empty())
    {
        std::cerr << "mpsParticlesToCsv: -time NAME is required (see -help)\n";
        return 1;
    }
    try
    {
        particleFileInfo info;
        // A time written by several ranks has the pieces' summary instead
        const bool pieces = !std::filesystem::exists(caseDir / time / "particles.vtp")
                            && std::filesystem::exists(caseDir / time / "particles.pvtp");
        const particles p = readParticleFile(caseDir / time / (pieces ? "particles.pvtp" : "particles.vtp"), info);
        const std::filesystem::path file =
            output.empty() ? caseDir / time / "particles.csv" : std::filesystem::path(output);
        std::ofstream out(file);
        out << std::setprecision(17) << "id,type,region,x,y,u,v,pressure,numberDensity,freeSurface";
        // The other fields of the file, in its order: a column each, a vector's components as NAME_x, NAME_y.
        csvColumns columns;
        p.fields.visit(columns);
        for (const std::string& name : columns.header) out << ',' << name;
        out << '\n';
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            out << p.id[i] << ',' << int(p.type[i]) << ',' << p.region[i] << ',' << p.position[i].x() << ','
                << p.position[i].y() << ',' << p.velocity[i].x() << ',' << p.velocity[i].y() << ',' << p.pressure[i]
                << ',' << p.numberDensity[i] << ',' << int(p.freeSurface[i]);
            for (const auto& column : columns.cells) out << ',' << column(i);
            out << '\n';
        }
        std::cout << "Wrote " << file.string() << ": " << p.size() << " particles\n";
    }
    catch (const std::exception& e)
    {
        std::cerr << "mpsParticlesToCsv: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
