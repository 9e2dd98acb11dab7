#include "functionObjects/runUp/runUp.H"

#include "io/dictionary.H"
#include "neighbour/neighbourList.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <vector>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<runUp> registration("runUp");

scalar lengthEntry(const dictionary& d, const std::string& key, scalar l0)
{
    const scalar value = d.getOrDefault<double>(key, 1.5);
    if (!(value > 0.0 && value <= 4.0)) d.fail(key, "keyword '" + key + "': expected a length in (0, 4] [l0]");
    return value * l0;
}

//- The root of i's cluster, halving the path on the way
std::int32_t root(std::vector<std::int32_t>& parent, std::int32_t i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

} // namespace

runUp::runUp(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), wall_(d.get<std::string>("wall")), wallLocation_(d.where("wall")), l0_(context.l0),
      distance_(lengthEntry(d, "distance", context.l0)), gap_(lengthEntry(d, "gap", context.l0))
{
    openFile(context, "runUp",
             "# Run-up on the wall region '" + wall_
                 + "': the top of the highest water on it connected to the body of water\n"
                   "# Time [s]\ty [m]\tx [m]\n");
}

runUp::point runUp::measure(const particles& p, int region, scalar l0, scalar distance, scalar gap)
{
    const std::size_t n = p.owned();
    // Fluid clusters: fluid particles closer than the gap are joined
    neighbourList list;
    list.build(p.position, std::max(gap, distance));
    std::vector<std::int32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        for (const std::int32_t j : list.neighbours(i))
            if (std::size_t(j) < n && p.type[j] == particleType::fluid
                && (p.position[j] - p.position[i]).squaredNorm() < gap * gap)
                parent[root(parent, std::int32_t(i))] = root(parent, j);
    }
    // The body of water: the largest cluster
    std::vector<std::int32_t> size(n, 0);
    std::int32_t body = -1;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        const std::int32_t r = root(parent, std::int32_t(i));
        if (++size[r] > (body < 0 ? 0 : size[body])) body = r;
    }
    point highest;
    scalar top = -std::numeric_limits<scalar>::infinity();
    for (std::size_t i = 0; body >= 0 && i < n; ++i)
    {
        if (p.type[i] != particleType::fluid || p.position[i].y() <= top || root(parent, std::int32_t(i)) != body)
            continue;
        const bool onWall =
            std::any_of(list.neighbours(i).begin(), list.neighbours(i).end(),
                        [&](std::int32_t j)
                        {
                            return p.type[j] == particleType::wall && p.region[j] == region
                                   && (p.position[j] - p.position[i]).squaredNorm() < distance * distance;
                        });
        if (!onWall) continue;
        top = p.position[i].y();
        highest = {p.position[i].x(), top + 0.5 * l0};
    }
    return highest;
}

void runUp::writeRow(std::ostream& os, const particles& p, scalar time)
{
    if (region_ < 0) region_ = wallRegion(p, wall_, wallLocation_);
    const point r = measure(p, region_, l0_, distance_, gap_);
    if (r.y > highest_)
    {
        highest_ = r.y;
        highestTime_ = time;
    }
    os << "\t" << r.y << "\t" << r.x;
}

std::string runUp::summary() const
{
    std::ostringstream s;
    s << "Run-up on '" << wall_ << "' (" << name() << "): ";
    if (std::isfinite(highest_))
        s << "highest " << highest_ << " m at t = " << highestTime_ << " s";
    else
        s << "no water reached it";
    return s.str();
}

} // namespace mps::functionObjects
