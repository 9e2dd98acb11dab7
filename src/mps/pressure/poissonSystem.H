/*---------------------------------------------------------------------------*\
Class
    mps::pressure::poissonSystem

Description
    The pressure Poisson equation of standard MPS (Koshizuka & Oka 1996),
    assembled directly in compressed-row form. Every particle that carries
    pressure (fluid or wall, not dummy) has a row, in particle order. For a
    particle i that is not a Dirichlet (surface) particle:

        -<lap p>_i + (alpha rho / dt^2) p_i = b_i

    with the Laplacian <lap p>_i = sum_j a_ij (p_j - p_i) of the case's
    Laplacian model, alpha the compressibility [1/Pa] and b_i the source. A Dirichlet particle
    has the row p_i = 0, and its neighbours carry its coupling on their
    diagonal only, so the matrix stays symmetric positive definite with a
    symmetric Laplacian (laplacianModel::symmetric; leastSquares is not). Dirichlet
    rows keep the system the same size from step to step while the particles
    keep their order, which lets the solver reuse its preconditioner.

    A cluster of unknowns that touches no Dirichlet particle has its pressure
    defined only up to a constant (the matrix is singular without the
    compressibility term, and nearly so with it); such a cluster gets its
    particle of least number density (lowest id on a tie) as a Dirichlet
    reference, p = 0, and the count is reported.

    Over several MPI ranks (parallel/particleDistribution) each rank has the
    rows of the particles it owns; its halo copies' rows come after them and
    are columns only (their owners have the equations), numbered with the
    owners' global row indices. The clusters are then found over all ranks.

    The coefficients come from the Laplacian model (laplacianModel), the
    source from the source model (ppeSource). This header holds no Trilinos
    types: the solve is in pressureSolver.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"

#include <cstddef>
#include <memory>

namespace mps
{
namespace parallel
{
class particleDistribution;
}
class laplacianModel;
class neighbourList;
class ppeSource;
} // namespace mps

namespace mps::pressure
{

//- A contiguous array owned elsewhere (std::span, which the C++17 translation unit of the
//  pressure solver cannot use)
template <class T> struct entryArray
{
    T* first = nullptr;
    std::size_t count = 0;

    T& operator[](std::size_t k) const { return first[k]; }
    std::size_t size() const { return count; }
    T* data() const { return first; }
};

//- Where assemble() writes the column indices and values of the matrix. The pressure solver hands
//  out the arrays its Trilinos matrix will keep (pressureSolver::newEntryStorage), so that the
//  entries are written once and never copied; without one, assemble() uses plain vectors.
class entryStorage
{
public:
    virtual ~entryStorage() = default;
    //- Room for this many entries; called once, before columns() and values()
    virtual void allocate(std::size_t entries) = 0;
    virtual std::int32_t* columns() = 0;
    virtual scalar* values() = 0;
};

struct poissonSystem
{
    //- Compressed rows, columns sorted, diagonal included; columns and values live in storage
    std::vector<std::int64_t> rowOffsets;
    entryArray<std::int32_t> columns;
    entryArray<scalar> values;
    std::shared_ptr<entryStorage> storage;
    std::vector<scalar> rhs;
    //- Row of each particle, -1 for dummy particles
    std::vector<std::int32_t> rowOf;
    //- Particle of each row, and its persistent id (the solver's test that the rows are unchanged)
    std::vector<std::int32_t> particleOf;
    std::vector<std::int64_t> rowIds;
    //- 1 where the row is the Dirichlet condition p = 0
    std::vector<std::uint8_t> dirichlet;
    //- Clusters that were given a reference particle (over all ranks)
    std::size_t referencedClusters = 0;
    //- Rows [0, ownedRows) are this rank's equations (all rows in a serial run); the rows after
    //  them are halo copies, columns only, and have no entries
    std::size_t ownedRows = 0;
    //- Over several ranks: every rank solves it together, rows of its own or none
    bool distributed = false;
    //- The index of each row among all ranks' rows (empty in a serial run: the row's own index)
    std::vector<std::int64_t> globalRow;

    //- Rows, halo copies' included
    std::size_t size() const { return particleOf.size(); }
    std::size_t unknowns() const;
};

//- Assemble from p.freeSurface (the Dirichlet particles) with the coefficients of laplacian and the
//  right-hand side of source (prepared for this step), alpha the compressibility [1/Pa], into
//  storage (plain vectors when null); over the ranks of distribution when it is given (collective;
//  the halo copies' positions, flags and number densities must be their owners')
poissonSystem assemble(const particles& p, const neighbourList& list, const laplacianModel& laplacian,
                       const ppeSource& source, scalar compressibility, scalar rho, scalar dt,
                       std::shared_ptr<entryStorage> storage = nullptr,
                       const parallel::particleDistribution* distribution = nullptr);

} // namespace mps::pressure
