#include "regularisation/collision/collision.H"
#include "regularisation/shifting/shifting.H"

#include "core/parallel.H"
#include "io/dictionary.H"
#include "kernel/weight.H"
#include "neighbour/neighbourList.H"
#include "operators/operators.H"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace mps::regularisations
{

namespace
{
const particleRegularisation::table::add<shifting> registration("shifting");
//- The `surface` entries, in the order of shifting::surfaceTreatment
const std::vector<std::string> surfaceNames{"fixed", "tangential", "inward"};
//- The mean grad C of the surface particles in range, as a fraction of a flat surface's, under
//  which they are taken to have no common normal
constexpr scalar weakNormal = 0.5;
//- The velocity gradient of correctVelocity: the uncorrected form where the stencil's moment matrix
//  has an eigenvalue under this fraction of the lattice's (the corrected pressure gradient's default)
constexpr scalar gradientConditionLimit = 0.1;
} // namespace

shifting::shifting(const dictionary& dict, scalar l0) : l0_(l0)
{
    coefficient_ = dict.getOrDefault<double>("coefficient", 2.0);
    const scalar radius = dict.getOrDefault<double>("radius", 2.1);
    const scalar maxShift = dict.getOrDefault<double>("maxShift", 0.1);
    if (!(coefficient_ >= 0.0 && std::isfinite(coefficient_)))
        dict.fail("coefficient", "keyword 'coefficient': expected a value >= 0");
    if (!(radius > 1.0 && radius <= 4.0)) dict.fail("radius", "keyword 'radius': expected a value in (1, 4] l0");
    if (!(maxShift > 0.0 && maxShift < 0.5))
        dict.fail("maxShift", "keyword 'maxShift': expected a value in (0, 0.5) l0");
    constantDiffusion_ = dict.getChoice("diffusion", {"velocity", "constant"}, "velocity") == "constant";
    correctVelocity_ = dict.getOrDefault<bool>("correctVelocity", false);
    const std::string surface = dict.getChoice("surface", surfaceNames, "fixed");
    surface_ = surfaceTreatment(std::find(surfaceNames.begin(), surfaceNames.end(), surface) - surfaceNames.begin());
    if (dict.found("collision")) guard_ = std::make_unique<collision>(dict.subDict("collision"), l0);
    radius_ = radius * l0;
    maxShift_ = maxShift * l0;
    n0_ = kernel::computeLatticeConstants(radius_, l0).n0;
    flatSurfaceGradient_ = nDim / n0_ * kernel::flatSurfaceSum(radius_, l0);
}

std::string shifting::description() const
{
    const std::string& surface = surfaceNames[std::size_t(surface_)];
    return "shifting, coefficient " + dictionary::text(coefficient_)
           + (constantDiffusion_ ? " (D = A l0^2)" : " (D = A l0 |u| dt)") + ", surface " + surface + ", radius "
           + dictionary::text(radius_) + " m, at most " + dictionary::text(maxShift_) + " m a step"
           + (correctVelocity_ ? ", velocity corrected to the shifted position" : "")
           + (guard_ ? "; first " + guard_->description() : "");
}

particleRegularisation::correction shifting::apply(particles& p, const neighbourList& list, scalar dt,
                                                   bool predicted) const
{
    const scalar re2 = radius_ * radius_;
    // The collisions first, on the positions as they are
    const correction guarded = guard_ ? guard_->apply(p, list, dt, predicted) : correction{};
    // The surface of the last pressure step. Before the first one nothing is flagged, and a
    // shift then would pull the surface particles out of the water: no shift in that step.
    // (On any rank: over several, every rank shifts or none.)
    const auto ownedFlags = p.freeSurface.begin() + std::ptrdiff_t(p.owned());
    if (!anyRank(std::any_of(p.freeSurface.begin(), ownedFlags, [](std::uint8_t f) { return f != 0; }))) return guarded;
    // In one pass over the neighbours of every fluid particle:
    // - whether it is at or next to the free surface (the `surface` treatment is theirs; a dry
    //   wall particle is flagged too, but it is not the water's surface);
    // - whether it is next to a moving wall (a paddle): not shifted, since the particles there
    //   are crowded and thinned by the wall's own motion, and a shift would add to its stroke;
    // - its concentration gradient (d/n0) sum_j r_ij w_ij / r_ij^2.
    std::vector<std::uint8_t> nearSurface(p.size(), 0), nearMovingWall(p.size(), 0);
    const scalar factor = nDim / n0_;
    std::vector<vector> gradC(p.size(), vector::Zero());
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid) return;
                        if (p.freeSurface[i]) nearSurface[i] = 1;
                        vector R = vector::Zero();
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            if (r2 >= re2) continue;
                            if (p.freeSurface[j] && p.type[j] == particleType::fluid) nearSurface[i] = 1;
                            if (p.type[j] != particleType::fluid && p.velocity[j].squaredNorm() > 0.0)
                                nearMovingWall[i] = 1;
                            if (r2 == 0.0) continue;
                            R += kernel::weight(std::sqrt(r2), radius_) / r2 * rij;
                        }
                        gradC[i] = factor * R;
                    });
    // The surface normal reads gradC at neighbours: a halo copy's is its owner's
    if (surface_ != surfaceTreatment::fixed) updateHalo(gradC);
    std::vector<vector> shift(p.size(), vector::Zero());
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid || nearMovingWall[i]) return;
                        vector g = gradC[i];
                        if (nearSurface[i])
                        {
                            if (surface_ == surfaceTreatment::fixed) return;
                            // The surface normal: the mean concentration gradient of the surface
                            // particles in range (it points into the water); `tangential` keeps
                            // the part of the shift along the surface, `inward` that and the
                            // part into the water.
                            vector m = p.freeSurface[i] ? gradC[i] : vector::Zero();
                            int surfaceParticles = p.freeSurface[i] ? 1 : 0;
                            for (const std::int32_t j : list.neighbours(i))
                                if (p.freeSurface[j] && p.type[j] == particleType::fluid
                                    && (p.position[j] - p.position[i]).squaredNorm() < re2)
                                {
                                    m += gradC[j];
                                    ++surfaceParticles;
                                }
                            // Where the surface particles' gradients do not agree on a normal (a
                            // drop, a jet, spray) there is no surface to keep: the shift is the
                            // bulk's, which pushes a close pair apart.
                            const scalar length = m.norm();
                            if (length > 0.0 && length >= weakNormal * surfaceParticles * flatSurfaceGradient_)
                            {
                                const vector n = m / length;
                                // n points into the water: the shift -D g keeps its inward part
                                const scalar gn = g.dot(n);
                                if (gn > 0.0 || surface_ == surfaceTreatment::tangential) g -= gn * n;
                            }
                        }
                        const scalar D = constantDiffusion_ ? coefficient_ * l0_ * l0_
                                                            : coefficient_ * l0_ * p.velocity[i].norm() * dt;
                        vector dr = -D * g;
                        const scalar length = dr.norm();
                        if (length > maxShift_) dr *= maxShift_ / length;
                        shift[i] = dr;
                    });
    // The velocity at the shifted position, from the velocities and positions before the shift
    std::vector<vector> velocityChange;
    if (correctVelocity_)
    {
        velocityChange.assign(p.size(), vector::Zero());
        forEachParticle(p.size(),
                        [&](std::size_t i)
                        {
                            if (shift[i].squaredNorm() == 0.0) return;
                            velocityChange[i] = operators::correctedGradient(p, list, p.velocity, radius_, n0_,
                                                                             gradientConditionLimit, i)
                                                * shift[i];
                        });
    }
    // Without correctVelocity the shift moves positions only, and the kinetic energy changed is
    // the collisions'.
    // The particles this rank owns; the halo copies take their owners' positions after it.
    correction result = guarded;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (shift[i].squaredNorm() == 0.0) continue;
        vector dr = shift[i];
        if (correctVelocity_)
        {
            const vector& du = velocityChange[i];
            if (predicted) dr += dt * du;
            result.kineticEnergyChange += 0.5 * ((p.velocity[i] + du).squaredNorm() - p.velocity[i].squaredNorm());
            p.velocity[i] += du;
        }
        p.position[i] += dr;
        result.displacement += dr;
        ++result.particles;
    }
    return result;
}

} // namespace mps::regularisations
