#include "regularisation/collision/collision.H"

#include "neighbour/neighbourList.H"

#include "core/parallel.H"
#include "io/dictionary.H"

namespace mps::regularisations
{

namespace
{
const particleRegularisation::table::add<collision> registration("collision");
}

collision::collision(const dictionary& dict, scalar l0)
{
    const scalar distance = dict.getOrDefault<double>("distance", 0.5);
    const scalar restitution = dict.getOrDefault<double>("restitution", 0.2);
    if (!(distance > 0.0 && distance < 1.0))
    {
        dict.fail("distance", "keyword 'distance': expected a value in (0, 1) l0");
    }
    if (!(restitution >= 0.0 && restitution <= 1.0))
    {
        dict.fail("restitution", "keyword 'restitution': expected a value in [0, 1]");
    }
    distance_ = distance * l0;
    restitution_ = restitution;
}

std::string collision::description() const
{
    return "collision, distance " + dictionary::text(distance_) + " m, restitution " + dictionary::text(restitution_);
}

particleRegularisation::correction collision::apply(particles& p, const neighbourList& list, scalar dt,
                                                    bool predicted) const
{
    const std::vector<vector> before(p.velocity);
    std::vector<std::uint8_t> collided(p.size(), 0);
    std::vector<vector> changes(p.size(), vector::Zero());
    const scalar d2 = distance_ * distance_;
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid)
                        {
                            return;
                        }
                        vector change = vector::Zero();
                        for (const std::int32_t j : list.neighbours(i))
                        {
                            const vector rij = p.position[j] - p.position[i];
                            const scalar r2 = rij.squaredNorm();
                            if (r2 >= d2 || r2 == 0.0)
                            {
                                continue;
                            }
                            const vector e = rij / std::sqrt(r2);
                            const scalar approach = (before[i] - before[j]).dot(e);
                            if (approach > 0.0)
                            {
                                // Equal masses share the momentum exchange; a fixed partner takes none of it.
                                const scalar share = p.type[j] == particleType::fluid ? 0.5 : 1.0;
                                change -= share * (1.0 + restitution_) * approach * e;
                            }
                        }
                        if (change.squaredNorm() > 0.0)
                        {
                            changes[i] = change;
                            collided[i] = 1;
                        }
                    });
    // Applied after the pass: positions read by other particles must not move under them.
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (!collided[i]) return;
                        p.velocity[i] += changes[i];
                        if (predicted) p.position[i] += dt * changes[i];
                    });
    correction result;
    // This rank's particles (halo copies are counted by their owners)
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (!collided[i]) continue;
        ++result.particles;
        result.kineticEnergyChange += 0.5 * (p.velocity[i].squaredNorm() - before[i].squaredNorm());
        // On r* the particle moves with the change now, on r^n with u^{n+1} at the end of the
        // step: dt times the change either way.
        result.displacement += dt * changes[i];
    }
    return result;
}

} // namespace mps::regularisations
