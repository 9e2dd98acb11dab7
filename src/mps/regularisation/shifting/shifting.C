#include "regularisation/shifting/shifting.H"
#include "regularisation/collision/collision.H"

#include "core/parallel.H"
#include "io/dictionary.H"
#include "kernel/weight.H"
#include "neighbour/neighbourList.H"

#include <algorithm>
#include <cmath>

namespace mps::regularisations
{

namespace
{
const particleRegularisation::table::add<shifting> registration("shifting");
}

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
    const std::string surface = dict.getChoice("surface", {"fixed", "tangential", "inward"}, "fixed");
    surface_ = surface == "fixed"        ? surfaceTreatment::fixed
               : surface == "tangential" ? surfaceTreatment::tangential
                                         : surfaceTreatment::inward;
    const scalar closeDistance = dict.getOrDefault<double>("closeDistance", 0.0);
    if (!(closeDistance >= 0.0 && closeDistance < radius))
        dict.fail("closeDistance", "keyword 'closeDistance': expected a value in [0, radius) l0");
    closeDistance_ = closeDistance * l0;
    if (dict.found("collision")) guard_ = std::make_unique<collision>(dict.subDict("collision"), l0);
    radius_ = radius * l0;
    maxShift_ = maxShift * l0;
    n0_ = kernel::computeLatticeConstants(radius_, l0).n0;
}

std::string shifting::description() const
{
    const char* surface = surface_ == surfaceTreatment::fixed        ? "fixed"
                          : surface_ == surfaceTreatment::tangential ? "tangential"
                                                                     : "inward";
    return "shifting, coefficient " + dictionary::text(coefficient_)
           + (constantDiffusion_ ? " (D = A l0^2)" : " (D = A l0 |u| dt)") + ", surface " + surface + ", radius "
           + dictionary::text(radius_) + " m, at most " + dictionary::text(maxShift_) + " m a step";
}

particleRegularisation::correction shifting::apply(particles& p, const neighbourList& list, scalar dt,
                                                   bool predicted) const
{
    const scalar re2 = radius_ * radius_;
    const correction guardResult = guard_ ? guard_->apply(p, list, dt, predicted) : correction{};
    // The surface of the last pressure step. Before the first one nothing is flagged, and a
    // shift then would pull the surface particles out of the water: no shift in that step.
    if (std::none_of(p.freeSurface.begin(), p.freeSurface.end(), [](std::uint8_t f) { return f != 0; }))
        return guardResult;
    // Particles at or next to the free surface stay where they are.
    std::vector<std::uint8_t> nearSurface(p.size(), 0);
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid) return;
                        if (p.freeSurface[i])
                        {
                            nearSurface[i] = 1;
                            return;
                        }
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            if (p.freeSurface[j] && (p.position[j] - p.position[i]).squaredNorm() < re2)
                            {
                                nearSurface[i] = 1;
                                return;
                            }
                        }
                    });
    // The concentration gradient (D/n0) sum_j r_ij w_ij / r_ij^2 of every fluid particle, and
    // the part of it from the pairs closer than closeDistance
    const scalar factor = nDim / n0_;
    const scalar close2 = closeDistance_ * closeDistance_;
    std::vector<vector> gradC(p.size(), vector::Zero()), gradClose(p.size(), vector::Zero());
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid) return;
                        vector R = vector::Zero(), Rclose = vector::Zero();
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            if (r2 >= re2 || r2 == 0.0) continue;
                            const vector term = kernel::weight(std::sqrt(r2), radius_) / r2 * rij;
                            R += term;
                            if (r2 < close2) Rclose += term;
                        }
                        gradC[i] = factor * R;
                        gradClose[i] = factor * Rclose;
                    });
    std::vector<vector> shift(p.size(), vector::Zero());
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid) return;
                        vector g = gradC[i];
                        if (nearSurface[i])
                        {
                            if (surface_ == surfaceTreatment::fixed) return;
                            // The surface normal: the mean concentration gradient of the surface
                            // particles in range without their close pairs (it points into the
                            // water); of the rest, only the part along the surface is kept. The
                            // close pairs are pushed apart in full.
                            vector m = p.freeSurface[i] ? vector(gradC[i] - gradClose[i]) : vector::Zero();
                            for (const std::int32_t j : list.neighbours(i))
                                if (p.freeSurface[j] && p.type[j] == particleType::fluid
                                    && (p.position[j] - p.position[i]).squaredNorm() < re2)
                                    m += gradC[j] - gradClose[j];
                            const scalar length = m.norm();
                            if (length == 0.0) return;
                            const vector n = m / length;
                            vector close = gradClose[i];
                            g -= close;
                            // n points into the water: the shift -D g keeps its inward part
                            const scalar gn = g.dot(n);
                            if (gn > 0.0 || surface_ == surfaceTreatment::tangential) g -= gn * n;
                            // The close pairs push a particle into the water, never out of it.
                            const scalar cn = close.dot(n);
                            if (cn > 0.0) close -= cn * n;
                            g += close;
                        }
                        const scalar D = constantDiffusion_ ? coefficient_ * l0_ * l0_
                                                            : coefficient_ * l0_ * p.velocity[i].norm() * dt;
                        vector dr = -D * g;
                        const scalar length = dr.norm();
                        if (length > maxShift_) dr *= maxShift_ / length;
                        shift[i] = dr;
                    });
    // Positions only: the kinetic energy is left as it was.
    correction result = guardResult;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (shift[i].squaredNorm() == 0.0) continue;
        p.position[i] += shift[i];
        result.displacement += shift[i];
        ++result.particles;
    }
    return result;
}

} // namespace mps::regularisations
