/*---------------------------------------------------------------------------*\
Class
    mps::particles

Description
    Particle data as a structure of arrays: one contiguous array per field.
    MPS loops touch few fields at a time, so each loop streams only what it
    uses. Particles are reordered by cell for locality (see
    neighbour/cellList); the persistent identity of a particle is its id.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"

#include <string>
#include <vector>

namespace mps
{

struct particles
{
    //- Position [m]
    std::vector<vector> position;
    //- Velocity [m/s]
    std::vector<vector> velocity;
    //- Pressure [Pa]
    std::vector<scalar> pressure;
    //- Particle number density [-]
    std::vector<scalar> numberDensity;
    //- Kind of particle
    std::vector<particleType> type;
    //- Free-surface flag of the standard criterion, delta0 (1 = surface)
    std::vector<std::uint8_t> freeSurface;
    //- Persistent identity, unchanged by reordering
    std::vector<std::int64_t> id;
    //- Index into regionNames
    std::vector<std::int32_t> region;

    // Optional fields: empty (no memory, no work, not written) unless the scene uses them.
    //- Where surface tension acts: delta1 of the auxiliary-cell-8 criterion, or delta0
    std::vector<std::uint8_t> surfaceLayer;
    //- Spray particles, delta2 of the auxiliary-cell-24 criterion (output only)
    std::vector<std::uint8_t> spray;
    //- Surface curvature [1/m], positive where the liquid is convex
    std::vector<scalar> curvature;
    //- Unit surface normal, pointing into the liquid
    std::vector<vector> normal;
    //- Surface-tension acceleration [m/s^2]
    std::vector<vector> surfaceTension;

    //- Names of the regions the generator made (fluid blocks, walls)
    std::vector<std::string> regionNames;

    std::size_t size() const { return position.size(); }

    void resize(std::size_t n);

    //- Append one particle with zero velocity and pressure
    void append(const vector& x, particleType t, std::int64_t identity, std::int32_t regionIndex);

    //- Give the optional fields storage, or drop it: the surface layer, the curvature, normal
    //  and acceleration of surface tension, the spray flag
    void enableSurfaceFields(bool layer, bool surfaceTension, bool spray);

    //- Reorder every field: new particle k is old particle order[k]; the particles an order leaves
    //  out are dropped
    void permute(const std::vector<std::int32_t>& order);

    //- Number of particles of one kind
    std::size_t count(particleType t) const;
};

} // namespace mps
