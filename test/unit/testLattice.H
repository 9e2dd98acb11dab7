// Square lattices of particles for the unit tests.
#pragma once

#include "core/particles.H"

#include <random>

namespace mps::test
{

//- nx x ny particles of one type, spacing l0, the first at (0, 0)
inline particles squareLattice(int nx, int ny, scalar l0, particleType type = particleType::fluid)
{
    particles p;
    std::int64_t id = 0;
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i) p.append(vector(i * l0, j * l0), type, id++, 0);
    }
    p.regionNames = {"lattice"};
    return p;
}

//- A square lattice whose particles are moved by up to `amplitude` l0 in each direction at random
inline particles disorderedLattice(int nx, int ny, scalar l0, scalar amplitude, unsigned seed)
{
    particles p = squareLattice(nx, ny, l0);
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> offset(-amplitude * l0, amplitude * l0);
    for (vector& x : p.position) x += vector(offset(random), offset(random));
    return p;
}

} // namespace mps::test
