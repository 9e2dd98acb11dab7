/*---------------------------------------------------------------------------*\
Class
    mps::laplacianModel

Description
    The Laplacian of the particle method, the family of `laplacian.type` in
    system/mpsSchemes: one definition that both the viscous term and the
    pressure Poisson matrix use. A Laplacian is a sum over pairs,

        <lap phi>_i = sum_{j != i} a_ij (phi_j - phi_i),

    over the neighbours that carry a value (fluid and wall; dummy particles
    take part in the number density only) within the Laplacian radius
    (radii.laplacian). The PPE matrix takes its rows from the same a_ij
    (pairCoefficients), the viscosity from apply().

    pairwiseLaplacian<Model> writes both loops for a model whose
    coefficient is c w(r_ij): the model gives c and w.

    Usage (system/mpsSchemes)
        laplacian:
          type: standard      # a registered model (mpsOvertoppingFoam -listModels)
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "kernel/discretisation.H"
#include "neighbour/neighbourList.H"

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mps
{

class laplacianModel
{
public:
    static constexpr const char* familyName = "Laplacian";
    //- Constructors by name: (the laplacian dictionary, the radii and lattice constants)
    using table = runTimeSelectionTable<laplacianModel, const dictionary&, const kernel::discretisation&>;

    //- The model of the `laplacian` entry of system/mpsSchemes (default standard)
    static std::unique_ptr<laplacianModel> New(const dictionary& schemes, const kernel::discretisation& disc);

    virtual ~laplacianModel() = default;

    //- <lap phi> of every particle that is not dummy (dummies: zero)
    virtual void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
                       std::vector<scalar>& result) const = 0;
    virtual void apply(const particles& p, const neighbourList& list, const std::vector<vector>& phi,
                       std::vector<vector>& result) const = 0;

    //- a_ij of particle i for each of its neighbours, in list order, into a (room for all of them);
    //  zero for every neighbour that does not couple (a dummy, at or beyond the radius, at r = 0)
    virtual void pairCoefficients(const particles& p, std::span<const std::int32_t> neighbours, std::size_t i,
                                  scalar* a) const = 0;

    //- a_ij == a_ji for every pair: the PPE matrix is symmetric (CG may solve it)
    virtual bool symmetric() const { return true; }

    //- Radius within which particles couple [m]
    virtual scalar radius() const = 0;

    virtual std::string description() const = 0;
    //- Written and tested for a run over several MPI ranks (doc/developerGuide.md)
    virtual bool distributed() const { return false; }
};

//- The loops of a Laplacian with a_ij = c w(r_ij): Model provides `scalar weight(scalar r) const`
//  (zero outside the radius) and `scalar coefficient() const` (c)
template <class Model> class pairwiseLaplacian : public laplacianModel
{
public:
    void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
               std::vector<scalar>& result) const override
    {
        sum(p, list, phi, result);
    }
    void apply(const particles& p, const neighbourList& list, const std::vector<vector>& phi,
               std::vector<vector>& result) const override
    {
        sum(p, list, phi, result);
    }

    void pairCoefficients(const particles& p, std::span<const std::int32_t> neighbours, std::size_t i,
                          scalar* a) const override
    {
        const Model& model = static_cast<const Model&>(*this);
        const scalar c = model.coefficient();
        const scalar re2 = model.radius() * model.radius();
        for (std::size_t k = 0; k < neighbours.size(); ++k)
        {
            const std::int32_t j = neighbours[k];
            // The list reaches beyond the radius (skin, larger radii): those pairs cost no root.
            const scalar r2 = (p.position[j] - p.position[i]).squaredNorm();
            a[k] = p.type[j] == particleType::dummy || !(r2 < re2) ? 0.0 : c * model.weight(std::sqrt(r2));
        }
    }

private:
    template <class Value>
    void sum(const particles& p, const neighbourList& list, const std::vector<Value>& phi,
             std::vector<Value>& result) const;
};

//- result_i = sum_j a_ij (phi_j - phi_i) with the coefficients of a row that rowCoefficients(i,
//  neighbours, a) writes into a (room for all of i's neighbours); zero where it returns false. For
//  the models whose coefficients are not c w(r_ij) and the velocity filter.
template <class Value, class RowCoefficients>
void sumOverRows(const particles& p, const neighbourList& list, const std::vector<Value>& phi,
                 std::vector<Value>& result, const RowCoefficients& rowCoefficients);

} // namespace mps

#include "core/parallel.H"

template <class Value, class RowCoefficients>
void mps::sumOverRows(const particles& p, const neighbourList& list, const std::vector<Value>& phi,
                      std::vector<Value>& result, const RowCoefficients& rowCoefficients)
{
    const Value zero = zeroOf<Value>();
    result.assign(p.size(), zero);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        const auto neighbours = list.neighbours(i);
                        thread_local std::vector<scalar> a;
                        a.resize(neighbours.size());
                        if (!rowCoefficients(i, neighbours, a.data())) return;
                        Value total = zero;
                        for (std::size_t k = 0; k < neighbours.size(); ++k)
                            if (a[k] != 0.0) total += a[k] * (phi[neighbours[k]] - phi[i]);
                        result[i] = total;
                    });
}

template <class Model>
template <class Value>
void mps::pairwiseLaplacian<Model>::sum(const particles& p, const neighbourList& list, const std::vector<Value>& phi,
                                        std::vector<Value>& result) const
{
    const Model& model = static_cast<const Model&>(*this);
    const Value zero = zeroOf<Value>();
    result.assign(p.size(), zero);
    // c sum_j w_ij (phi_j - phi_i): the coefficient outside the sum, as the matrix has it
    const scalar c = model.coefficient();
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] == particleType::dummy) return;
                        Value total = zero;
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.type[j] != particleType::dummy)
                                total += (phi[j] - phi[i]) * model.weight((p.position[j] - p.position[i]).norm());
                        }
                        result[i] = c * total;
                    });
}
