/*---------------------------------------------------------------------------*\
Class
    mps::freeSurface::freeSurfaceCriterion

Description
    Which particles are on the free surface, the family of `freeSurface.type`
    in system/mpsSchemes. A criterion gives two sets:

      the free-surface particles, delta0 (paper eq. 6): n*_i < beta n0 for a
        fluid or wall particle. They get the Dirichlet value p = 0 in the
        pressure Poisson equation, whichever criterion is chosen;
      the surface layer, where surface tension acts: the fluid particles of
        delta0 (numberDensity), or those of them that pass a further test
        (auxiliaryCell8, delta1).

    Usage (system/mpsSchemes)
        freeSurface:
          type: numberDensity   # a registered criterion (mpsOvertoppingFoam -listModels)
          beta: 0.97            # threshold on n* / n0 [-], default 0.97
          ...                   # the entries of the criterion
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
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

    //- Reads beta
    explicit freeSurfaceCriterion(const dictionary& dict);
    virtual ~freeSurfaceCriterion() = default;

    //- Add the particle fields the criterion writes (the surface layer, when it has its own)
    virtual void addFields(particles&) const {}

    //- delta0 into p.freeSurface, from p.numberDensity (n*) and the reference n0
    void markFreeSurface(particles& p, scalar n0) const;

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

private:
    scalar beta_;
};

} // namespace mps::freeSurface
