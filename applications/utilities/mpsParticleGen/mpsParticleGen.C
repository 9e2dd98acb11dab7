/*---------------------------------------------------------------------------*\
Application
    mpsParticleGen

Description
    The blockMesh of mpsOvertoppingFoam: reads system/particleDict and writes
    the initial particles, 0/particles.vtp, and particles.pvd.

Usage
    mpsParticleGen [-case DIR] [-help]
\*---------------------------------------------------------------------------*/
#include "generation/particleGenerator/particleGenerator.H"
#include "io/dictionary.H"
#include "io/timeDirectories.H"

#include <iostream>

using namespace mps;

int main(int argc, char* argv[])
{
    std::filesystem::path caseDir = ".";
    for (int a = 1; a < argc; ++a)
    {
        const std::string arg = argv[a];
        if (arg == "-help" || arg == "--help")
        {
            std::cout << "Usage: mpsParticleGen [-case <dir>] [-help]\n"
                         "Reads system/particleDict and writes 0/particles.vtp.\n";
            return 0;
        }
        if (arg == "-case" && a + 1 < argc)
        {
            caseDir = argv[++a];
            continue;
        }
        std::cerr << "mpsParticleGen: unknown option or missing value: '" << arg << "'\n";
        return 1;
    }
    try
    {
        const particleGenerator generator(caseDir);
        particleFileInfo info;
        const particles p = generator.generate(info);
        writeTimeDirectory(caseDir, "0", p, info, timeState{});
        writeTimeSeries(caseDir);
        std::cout << "mpsParticleGen: l0 = " << info.particleSpacing << " m, " << generator.wallLayers() << " wall and "
                  << generator.dummyLayers() << " dummy layers\n"
                  << "Wrote " << (caseDir / "0/particles.vtp").string() << ": " << p.size() << " particles ("
                  << p.count(particleType::fluid) << " fluid, " << p.count(particleType::wall) << " wall, "
                  << p.count(particleType::dummy) << " dummy)\n";
        for (std::size_t r = 0; r < p.regionNames.size(); ++r)
        {
            std::size_t n = std::count(p.region.begin(), p.region.end(), static_cast<std::int32_t>(r));
            std::cout << "    region " << p.regionNames[r] << ": " << n << " particles\n";
        }
        return 0;
    }
    catch (const inputError& e)
    {
        std::cerr << "\n--> FOAM FATAL IO ERROR:\n" << e.what() << "\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "\n--> FOAM FATAL ERROR:\n" << e.what() << "\n";
        return 1;
    }
}
