#include "boundary/absorption/dampingZone/dampingZone.H"

#include "core/parallel.H"

#include <cmath>
#include <numbers>
#include <sstream>

namespace mps::absorptions
{

namespace
{
const absorption::table::add<dampingZone> registration("dampingZone");
}

dampingZone::dampingZone(const dictionary& d)
    : start_(d.get<double>("start")), end_(d.get<double>("end")), strength_(d.get<double>("strength")),
      whereStart_(d.where("start"))
{
    if (!(end_ > start_))
        d.fail("end", "keyword 'end': expected a value greater than start (" + std::to_string(start_) + ")");
    if (!(strength_ >= 0.0 && std::isfinite(strength_)))
        d.fail("strength", "keyword 'strength': expected a number >= 0 [1/s]");
}

void dampingZone::checkAgainstTheWater(scalar waterStart, scalar waterEnd) const
{
    if (start_ < waterEnd && end_ > waterStart) return;
    std::ostringstream s;
    s << whereStart_ << ": keyword 'start': the damping zone [" << start_ << ", " << end_
      << "] m holds no water: the water spans x = " << waterStart << " to " << waterEnd
      << " m at the start; expected a zone over the far end of the water";
    throw inputError(s.str());
}

scalar dampingZone::profile(scalar x) const
{
    if (x <= start_) return 0.0;
    if (x >= end_) return 1.0;
    const scalar s = std::sin(0.5 * std::numbers::pi * (x - start_) / (end_ - start_));
    return s * s;
}

void dampingZone::apply(particles& p, scalar dt) const
{
    forEachParticle(p.size(),
                    [&](std::size_t i)
                    {
                        if (p.type[i] != particleType::fluid) return;
                        p.velocity[i] *= factor(p.position[i].x(), dt);
                    });
}

std::string dampingZone::description() const
{
    return "dampingZone, x from " + std::to_string(start_) + " to " + std::to_string(end_) + " m, strength "
           + std::to_string(strength_) + " 1/s";
}

} // namespace mps::absorptions
