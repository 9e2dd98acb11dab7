/*---------------------------------------------------------------------------*\
Description
    Particle files: VTK XML PolyData (.vtp), one vertex per particle, written
    and read with VTK's own XML writer and reader (binary appended, zlib
    compressed, Float64 positions and velocities so that a restart is exact).

    Point data: id, type, region, velocity, pressure (always: a restart reads
    them), numberDensity and freeSurface (optional: derived again every step),
    and the fields the models added (core/fieldRegistry.H): the optional
    ones when chosen, the restart ones always. Reading keeps every other
    array as a field of its own (flags, integers, scalars or vectors, by the
    array's type), for the model that adds it again. Field data:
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
//- Write p with its restart fields and, of the optional fields (numberDensity, freeSurface and
//  the written fields of p.fields), those in `optional` (all of them when it is null)
void writeParticleFile(const std::filesystem::path& file, const particles& p, const particleFileInfo& info,
                       const std::vector<std::string>* optional = nullptr);

//- A file written by several ranks (ParaView's parallel PolyData): the summary particles.pvtp and
//  beside it one piece a rank, particles_<piece>.vtp (piece = the rank)
std::filesystem::path particlePieceFile(const std::filesystem::path& summary, int piece);
//- Write the first `count` particles of p as piece `piece` of the file `summary` (each rank its
//  own, no communication)
void writeParticlePiece(const std::filesystem::path& summary, const particles& p, std::size_t count,
                        const particleFileInfo& info, int piece, const std::vector<std::string>* optional = nullptr);
//- Write the summary of `pieces` pieces written already, its arrays those of p (every piece has
//  the same; one rank)
void writeParticleSummary(const std::filesystem::path& summary, const particles& p, const particleFileInfo& info,
                          int pieces, const std::vector<std::string>* optional = nullptr);

//- Read a particle file (.vtp, or the pieces of a .pvtp as one); throws inputError naming the file
//  and the missing array on a bad file. pieceSizes (if given): the particles of each piece of a
//  .pvtp, in the order they were read; empty for a .vtp
particles readParticleFile(const std::filesystem::path& file, particleFileInfo& info,
                           std::vector<std::size_t>* pieceSizes = nullptr);

} // namespace mps
