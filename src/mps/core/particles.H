/*---------------------------------------------------------------------------*\
Class
    mps::particles

Description
    Particle data as a structure of arrays: one contiguous array per field.
    MPS loops touch few fields at a time, so each loop streams only what it
    uses. Particles are reordered by cell for locality (see
    neighbour/neighbourList); the persistent identity of a particle is its id.

    The core fields are members; the fields a model needs besides them (the
    surface layer, the curvature of surface tension, a shift vector) are
    added to `fields` by the model, in one line (addField), and follow the
    particles from then on: resized, reordered, copied, written and read
    back with the rest (core/fieldRegistry.H).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fieldRegistry.H"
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

    //- The fields models add: nothing (no memory, no work, not written) unless a model in use adds it
    fieldRegistry fields;

    //- Names of the regions the generator made (fluid blocks, walls)
    std::vector<std::string> regionNames;

    //- In a run over several MPI ranks, the last `halo` particles are copies of other ranks'
    //  particles near this rank's sub-domain (parallel/particleDistribution); 0 in a serial run
    std::size_t halo = 0;

    //- The particles held, halo copies included
    std::size_t size() const { return position.size(); }
    //- The particles of this rank: [0, owned())
    std::size_t owned() const { return size() - halo; }

    void resize(std::size_t n);

    //- Append one particle with zero velocity and pressure
    void append(const vector& x, particleType t, std::int64_t identity, std::int32_t regionIndex);

    //- Add a field of one value per particle, zero (or, for a restart field, as read from the
    //  particle file), or take over the one of that name that is there
    template <class T> std::vector<T>& addField(const std::string& name, fieldOptions options = {})
    {
        return fields.add<T>(name, size(), options);
    }

    //- Reorder every field: new particle k is old particle order[k]; the particles an order leaves
    //  out are dropped
    void permute(const std::vector<std::int32_t>& order);

    //- Number of particles of one kind among this rank's (halo copies not counted)
    std::size_t count(particleType t) const;

    //- The index of region `name` among regionNames (-1 if there is none), and the names, each
    //  after a space, for a message that lists them
    std::int32_t regionIndex(const std::string& name) const;
    std::string regionList() const;

    //- Every field of the particles `which` (core and registered), appended to out, for another
    //  rank; the rank that reads it has the same fields (the same case and models)
    void pack(const std::vector<std::int32_t>& which, parallel::byteBuffer& out) const;
    //- What pack wrote for `count` particles, over the particles [first, first + count) (the
    //  particles must be there: resize first to append)
    void unpack(parallel::unpacker& in, std::size_t first, std::size_t count);
    //- What pack wrote, appended; returns how many particles it held
    std::size_t unpackAppend(parallel::unpacker& in);
    //- The bytes pack() writes for `count` particles
    std::size_t packedBytes(std::size_t count) const;
};

} // namespace mps
