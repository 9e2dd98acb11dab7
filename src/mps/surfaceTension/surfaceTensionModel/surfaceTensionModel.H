/*---------------------------------------------------------------------------*\
Class
    mps::surfaceTensionModel

Description
    Surface tension as a body force on the surface layer (Nomura, Koshizuka,
    Oka & Obata 2001; method.md section 4), the family of
    `surfaceTension.model` in system/mpsSchemes:

        a_i = sigma kappa_i n_i / (rho d_st)

    for the fluid particles of the surface layer (delta0, or delta1 of the
    auxiliary-cell-8 criterion), d_st the layer thickness. Counts are of fluid
    particles only [decision]: a wall neither adds liquid nor removes it.
    The models differ in the curvature kappa and in which particles of the
    layer carry the force; they share the normal and the force.

    Normal (paper eq. 13-14): central differences of the step-weight count
    N(x) = #{fluid j : |x - r_j| <= re_st} at r_i +- l0 e_x, r_i +- l0 e_y;
    n = grad N / |grad N| points into the liquid.

    Usage (system/mpsSchemes; sigma in constant/transportProperties)
        surfaceTension:
          model: nomura          # none | a registered model (mpsOvertoppingFoam -listModels)
          radius: 3.1            # re_st [l0]
          layerThickness: 1.55   # d_st [l0]; the default is the model's
          ...                    # the entries of the model

    With `model: none` (the default) there is no surface tension, and the
    other entries are kept unread for when it is switched on.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/runTimeSelectionTable.H"
#include "parallel/haloExchanges.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mps
{

class neighbourList;

class surfaceTensionModel : public parallel::haloExchanges
{
public:
    //- What every model is built from besides its dictionary
    struct context
    {
        //- Surface-tension coefficient [N/m]
        scalar sigma = 0.0;
        //- Particle spacing [m]
        scalar l0 = 0.0;
        //- The layer is delta1 of auxiliaryCell8, not delta0 (it sets the default d_st)
        bool auxiliaryCellLayer = false;
    };

    static constexpr const char* familyName = "surface-tension model";
    //- Constructors by name: (the surfaceTension dictionary, context)
    using table = runTimeSelectionTable<surfaceTensionModel, const dictionary&, const context&>;

    //- From the `surfaceTension` entry of system/mpsSchemes; null for `model: none`
    static std::unique_ptr<surfaceTensionModel> New(const dictionary& schemes, const context& c);

    //- Reads radius and layerThickness, defaultLayerThickness [l0] being the model's
    surfaceTensionModel(const dictionary& dict, const context& c, scalar defaultLayerThickness);
    virtual ~surfaceTensionModel() = default;

    //- Add the particle fields: the surface layer, curvature [1/m] (positive where the liquid is
    //  convex), unit normal (into the liquid) and the acceleration [m/s^2]
    void addFields(particles& p) const;

    //- The acceleration of every particle [m/s^2], from computeAcceleration
    const std::vector<vector>& acceleration(const particles& p) const;

    //- Curvature and normal of every particle with layer[i] set (others: zero), and the particles
    //  that carry the force
    virtual void computeCurvature(particles& p, const neighbourList& list, const std::vector<std::uint8_t>& layer,
                                  std::vector<std::uint8_t>& carriers) const = 0;

    //- The acceleration sigma kappa n / (rho d_st) on the carriers, from the curvature and normal
    void computeAcceleration(particles& p, const std::vector<std::uint8_t>& carriers, scalar rho) const;

    //- Distance the neighbour list must reach [m]
    virtual scalar reach() const { return radius_ + l0_; }

    //- Capillary time-step limit sqrt(rho_avg l0^3 / (2 pi sigma)), rho_avg = rho/2 (Brackbill et al. 1992)
    scalar capillaryDeltaT(scalar rho) const;

    virtual std::string description() const;
    scalar sigma() const { return sigma_; }
    //- Written and tested for a run over several MPI ranks (doc/developerGuide.md)
    virtual bool distributed() const { return false; }

protected:
    //- The registered name, for the description
    virtual std::string name() const = 0;

    //- Unit normal of particle i from the fluid count at r_i +- l0 e_d; zero where the count does
    //  not change (no direction: no force)
    vector countNormal(const particles& p, const neighbourList& list, std::size_t i) const;

    //- The start of computeCurvature for particle i: its curvature and normal cleared, and for a
    //  fluid particle of the layer its normal (countNormal) set and returned; zero when the model
    //  has nothing to compute for it
    vector startParticle(const particles& p, const neighbourList& list, const std::vector<std::uint8_t>& layer,
                         std::size_t i, std::vector<scalar>& curvature, std::vector<vector>& normals) const;

    scalar sigma_;
    scalar l0_;
    //- re_st [m]
    scalar radius_;
    //- d_st [m]
    scalar layerThickness_;
};

} // namespace mps
