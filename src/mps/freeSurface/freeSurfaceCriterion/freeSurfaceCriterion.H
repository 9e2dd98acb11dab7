/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::freeSurfaceCriterion

Description
    Which particles are on the free surface, the family of `freeSurface.type`
    in system/mpsSchemes. A criterion gives two sets:

      the free-surface particles, delta0 (paper eq. 6): n*_i < beta n0 for a
        fluid or wall particle. They get the Dirichlet value p = 0 in the
        pressure Poisson equation, whichever criterion is chosen. With
        `dirichlet: emptyCell` a particle of delta0 keeps p = 0 only when one
        of the 8 auxiliary cells around it (freeSurface/auxiliaryCells) is
        empty, so that a hole in the water's bulk (n* low, no air beside) is
        not a free surface [decision, doc/waves.md]. With `release`
        above beta the test has hysteresis: a particle flagged in the last
        pressure step stays flagged until n* >= release n0, so that the flags
        do not flip at every step on particle-scale jitter of n* (measured: a
        fifth of the flagged particles flipped each step, whatever the step);
      the surface layer, where surface tension acts: the fluid particles of
        delta0 (numberDensity), or those of them that pass a further test
        (auxiliaryCell8, delta1).

    Usage (system/mpsSchemes)
        freeSurface:
          type: numberDensity   # a registered criterion (mpsOvertoppingFoam -listModels)
          beta: 0.97            # threshold on n* / n0 [-], default 0.97
          release: 0.97         # a particle of the last step's set leaves it only where
                                # n* >= release n0 [-], default beta (no hysteresis)
          dirichlet: numberDensity  # p = 0 on delta0 (default), or emptyCell: on
                                # the particles of delta0 with an empty auxiliary cell
          cellSize: 1.0         # d_sc [l0] of the auxiliary cells (emptyCell)
          ...                   # the entries of the criterion
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "freeSurface/auxiliaryCells/auxiliaryCells.H"
#include "io/runTimeSelectionTable.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mps
{
class neighbourList;
}

namespace mps::freeSurface
{

class freeSurfaceCriterion
{
public:
    static constexpr const char* familyName = "free-surface criterion";
    //- The particle field of the surface layer (flags)
    static constexpr const char* layerField = "surfaceLayer";
    //- Constructors by name: (the freeSurface dictionary, l0 [m])
    using table = runTimeSelectionTable<freeSurfaceCriterion, const dictionary&, scalar>;

    //- The criterion of freeSurface.type (default numberDensity), dict being the freeSurface entry
    static std::unique_ptr<freeSurfaceCriterion> New(const dictionary& dict, scalar l0);

    //- Reads beta and the Dirichlet set (l0 [m] for the auxiliary cells)
    freeSurfaceCriterion(const dictionary& dict, scalar l0);
    virtual ~freeSurfaceCriterion() = default;

    //- Add the particle fields the criterion writes (the surface layer, when it has its own)
    virtual void addFields(particles&) const {}

    //- The Dirichlet particles into p.freeSurface, from p.numberDensity (n*), the reference n0 and,
    //  for dirichlet: emptyCell, the neighbours of list (reaching dirichletReach())
    void markFreeSurface(particles& p, scalar n0, const neighbourList& list) const;

    //- Distance the list handed to markFreeSurface must reach [m] (0: the list is not read)
    scalar dirichletReach() const { return emptyCell_ ? cells_.reach(1) : 0.0; }

    //- The surface layer into layer (sized to the particles), from p.freeSurface
    virtual void markSurfaceLayer(const particles& p, const neighbourList& list,
                                  std::vector<std::uint8_t>& layer) const = 0;

    //- Distance the list handed to markSurfaceLayer must reach [m]
    virtual scalar layerReach() const = 0;

    //- Is the surface layer a set of its own (an output field), not just the fluid particles of delta0?
    virtual bool hasOwnLayer() const = 0;

    //- One line for the log
    virtual std::string description() const;

    //- Threshold on n* / n0 [-]
    scalar beta() const { return beta_; }

protected:
    //- The auxiliary cells of side cellSize (the emptyCell set, the auxiliaryCell8 layer)
    const auxiliaryCells& cells() const { return cells_; }

    //- Is one of the 8 auxiliary cells around particle i empty (n_np1 <= 7, paper eq. 17)?
    bool emptyCellAround(const particles& p, const neighbourList& list, std::size_t i) const
    {
        return auxiliaryCells::innerCount(cells_.occupancy(p, list, i, 1)) <= 7;
    }

private:
    scalar beta_;
    scalar release_;
    //- p = 0 only where an auxiliary cell is empty (dirichlet: emptyCell)
    bool emptyCell_;
    auxiliaryCells cells_;
};

} // namespace mps::freeSurface
