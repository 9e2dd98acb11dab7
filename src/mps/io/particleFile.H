/*---------------------------------------------------------------------------*\
Description
    Particle files: VTK XML PolyData (.vtp), one vertex per particle, written
    and read with VTK's own XML writer and reader (binary appended, zlib
    compressed, Float64 positions and velocities so that a restart is exact).

    Point data: id, type, region, velocity, pressure (always: a restart reads
    them), and the optional fields in use: numberDensity, freeSurface,
    surfaceLayer, spray, curvature, normal, surfaceTension (derived again
    every step, so a restart does not need them). Field data:
    particleSpacing, domainMin, domainMax, regionNames and TimeValue (which
    ParaView shows as the time).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"

#include <filesystem>
#include <string>
#include <vector>

namespace mps
{

//- What a particle file carries besides the per-particle fields
struct particleFileInfo
{
    //- Initial particle spacing l0 [m]
    scalar particleSpacing = 0.0;
    //- Box that no particle may leave [m]
    vector domainMin = vector::Zero();
    vector domainMax = vector::Zero();
    //- Simulation time of the state [s]
    scalar time = 0.0;
};

//- The point-data fields a restart reads, written to every file
const std::vector<std::string>& restartFields();
//- The point-data fields a file may leave out (the controlDict's writeFields chooses among them)
const std::vector<std::string>& optionalFields();

//- Write p with its restart fields and, of the optional fields in use, those in `optional`
//  (all of them when it is null)
void writeParticleFile(const std::filesystem::path& file, const particles& p, const particleFileInfo& info,
                       const std::vector<std::string>* optional = nullptr);

//- Read a particle file; throws inputError naming the file and the missing array on a bad file
particles readParticleFile(const std::filesystem::path& file, particleFileInfo& info);

} // namespace mps
