#include "functionObjects/forces/forces.H"

#include "io/dictionary.H"
#include "kernel/weight.H"
#include "neighbour/neighbourList.H"
#include "parallel/byteBuffer.H"

#include <cmath>
#include <utility>
#include <vector>
#include <sstream>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<forces> registration("forces");

bool inBox(const vector& x, const vector& lo, const vector& hi)
{
    return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
}
} // namespace

forces::forces(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), wall_(d.get<std::string>("wall")), wallLocation_(d.where("wall")),
      boxMin_(vector::Constant(-std::numeric_limits<scalar>::max())),
      boxMax_(vector::Constant(std::numeric_limits<scalar>::max())),
      momentPoint_(d.getOrDefault<vector>("momentPoint", vector::Zero())), l0_(context.l0)
{
    if (d.found("box"))
    {
        const dictionary box = d.subDict("box");
        boxMin_ = box.get<vector>("min");
        boxMax_ = box.get<vector>("max");
        box.checkUnknownKeys();
        if (!(boxMin_.array() < boxMax_.array()).all())
            box.fail("max", "keyword 'max': expected a corner above and to the right of 'min' [m]");
        boxed_ = true;
    }
    std::ostringstream header;
    header << "# Force of the water on the faces of the wall region '" << wall_ << "'";
    if (boxed_)
        header << " in the box (" << boxMin_.x() << " " << boxMin_.y() << ") - (" << boxMax_.x() << " "
               << boxMax_.y() << ") m";
    header << ", per metre of width; M about (" << momentPoint_.x() << " " << momentPoint_.y()
           << ") m, counter-clockwise positive\n"
           << "# Time [s]\tFx [N/m]\tFy [N/m]\tM [N m/m]\n";
    openFile(context, "forces", header.str());
}

std::unordered_map<std::int64_t, vector> forces::faces(const particles& p, int region, scalar l0,
                                                       const vector& boxMin, const vector& boxMax)
{
    const scalar radius = 2.1 * l0;
    neighbourList list;
    list.build(p.position, radius);
    std::unordered_map<std::int64_t, vector> result;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] != particleType::wall || p.region[i] != region || !inBox(p.position[i], boxMin, boxMax))
            continue;
        // Away from the solid: minus the kernel-weighted mean direction of the solid neighbours
        vector towardsSolid = vector::Zero();
        for (const std::int32_t j : list.neighbours(i))
        {
            if (p.type[j] == particleType::fluid) continue;
            const vector r = p.position[j] - p.position[i];
            const scalar distance = r.norm();
            if (distance > 0.0) towardsSolid += kernel::weight(distance, radius) * r / distance;
        }
        if (!(towardsSolid.norm() > 0.0)) continue;
        const vector normal = -towardsSolid.normalized();
        // On a face when no solid particle stands in front of it: half a spacing or more along the
        // normal, less than half a spacing to the side (a concave corner's other face is to the side)
        bool face = true;
        for (const std::int32_t j : list.neighbours(i))
        {
            if (p.type[j] == particleType::fluid) continue;
            const vector r = p.position[j] - p.position[i];
            const scalar ahead = r.dot(normal);
            if (ahead >= 0.5 * l0 && (r - ahead * normal).norm() < 0.5 * l0) face = false;
        }
        if (face) result[p.id[i]] = normal;
    }
    return result;
}

forces::load forces::integrate(const particles& p, const std::unordered_map<std::int64_t, vector>& faces, scalar l0,
                               const vector& c)
{
    load f;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] != particleType::wall) continue;
        const auto face = faces.find(p.id[i]);
        if (face == faces.end()) continue;
        const vector& n = face->second;
        const vector force = -p.pressure[i] * l0 * n;
        const vector arm = p.position[i] + 0.5 * l0 * n - c;
        f.Fx += force.x();
        f.Fy += force.y();
        f.M += arm.x() * force.y() - arm.y() * force.x();
    }
    return f;
}

particles forces::solidsOfAllRanks(const particles& p) const
{
    // (id, type, region, position) of this rank's wall and dummy particles, to every rank
    parallel::byteBuffer mine;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] == particleType::fluid) continue;
        parallel::pack(mine, p.id[i]);
        parallel::pack(mine, p.type[i]);
        parallel::pack(mine, p.region[i]);
        parallel::pack(mine, p.position[i].data(), nDim);
    }
    particles solids;
    solids.regionNames = p.regionNames;
    for (const parallel::byteBuffer& theirs : comm().allGather(mine))
    {
        parallel::unpacker in(theirs);
        while (!in.done())
        {
            const auto id = in.read<std::int64_t>();
            const auto type = in.read<particleType>();
            const auto region = in.read<std::int32_t>();
            vector x;
            in.read(x.data(), nDim);
            solids.append(x, type, id, region);
        }
    }
    return solids;
}

void forces::writeRow(std::ostream& os, const particles& p, scalar time)
{
    if (!faces_)
    {
        // The faces from every rank's walls (a rank's own block has walls cut at its edges)
        const particles solids = solidsOfAllRanks(p);
        const std::int32_t region = wallRegion(solids, wall_, wallLocation_);
        faces_ = faces(solids, region, l0_, boxMin_, boxMax_);
        if (faces_->empty())
            throw inputError(wallLocation_ + ": keyword 'wall': the wall region '" + wall_ + "' has no face particle"
                             + (boxed_ ? std::string(" in the box") : std::string())
                             + "; expected the faces of a structure (system/particleDict)");
    }
    load f = integrate(p, *faces_, l0_, momentPoint_);
    std::vector<double> sums{f.Fx, f.Fy, f.M};
    comm().sum(sums);
    f = {sums[0], sums[1], sums[2]};
    using entry = std::pair<extreme*, scalar>;
    for (const auto& [largest, value] : {entry{&Fx_, f.Fx}, entry{&Fy_, f.Fy}, entry{&M_, f.M}})
        if (std::isnan(largest->time) || std::abs(value) > std::abs(largest->value)) *largest = {value, time};
    os << "\t" << f.Fx << "\t" << f.Fy << "\t" << f.M;
}

std::string forces::summary() const
{
    std::ostringstream s;
    s << "Forces on '" << wall_ << "' (" << name() << "): largest Fx " << Fx_.value << " N/m at t = " << Fx_.time
      << " s, Fy " << Fy_.value << " N/m at t = " << Fy_.time << " s, M " << M_.value << " N m/m at t = " << M_.time
      << " s";
    return s.str();
}

} // namespace mps::functionObjects
