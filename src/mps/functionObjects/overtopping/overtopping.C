#include "functionObjects/overtopping/overtopping.H"

#include "io/dictionary.H"
#include "parallel/byteBuffer.H"

#include <cmath>
#include <limits>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<overtopping> registration("overtopping");
}

overtopping::overtopping(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), crest_(d.get<vector>("crest")),
      sign_(d.getChoice("landward", {"right", "left"}, "right") == "right" ? 1 : -1),
      particleVolume_(context.l0 * context.l0), crestWhere_(d.where("crest")), l0_(context.l0)
{
    if (const std::string outside = context.outsideDomain(crest_); !outside.empty())
        d.fail("crest", "keyword 'crest': " + outside + "; expected the crest of a wall inside it");
    std::ostringstream header;
    header << "# Overtopping over the crest at (" << crest_.x() << " " << crest_.y() << ") m towards "
           << (sign_ > 0 ? "+x" : "-x") << "; volume per unit width, l0^2 = " << particleVolume_
           << " m^2 per particle\n"
           << "# Time [s]\trate [m^2/s]\tvolume [m^2]\tparticles [-]\n";
    openFile(context, "overtopping", header.str());
}

overtopping::overtopping(const vector& crest, int landwardSign, scalar l0)
    : functionObject("overtopping"), crest_(crest), sign_(landwardSign), particleVolume_(l0 * l0), l0_(l0)
{
}

void overtopping::reserve(std::int64_t id)
{
    if (std::size_t(id) >= wasLandward_.size())
    {
        wasLandward_.resize(std::size_t(id) + 1, 0);
        isCounted_.resize(std::size_t(id) + 1, 0);
    }
}

void overtopping::update(particles& p, scalar, scalar)
{
    // Each rank follows the particles it owns. Over several ranks every rank then applies every
    // rank's changes, so that each holds the flags of every id, and a particle that moves to
    // another rank keeps its history there; a change is id * 4 + 2 (landward now) + 1 (counted now).
    if (!started_) checkOnAWall(p);
    std::vector<std::int64_t> changes;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] != particleType::fluid) continue;
        const std::int64_t id = p.id[i];
        reserve(id);
        const bool now = landward(p.position[i]);
        // The first call only records where everything is: water already landward is not overtopping.
        const bool counts = started_ && now && !wasLandward_[id] && !isCounted_[id] && p.position[i].y() > crest_.y();
        if (counts || now != bool(wasLandward_[id])) changes.push_back(id * 4 + (now ? 2 : 0) + (counts ? 1 : 0));
    }
    auto apply = [&](const std::vector<std::int64_t>& all)
    {
        for (const std::int64_t change : all)
        {
            const std::int64_t id = change / 4;
            reserve(id);
            wasLandward_[id] = (change & 2) != 0;
            if (change & 1)
            {
                isCounted_[id] = 1;
                ++counted_;
            }
        }
    };
    if (!comm().parallel())
        apply(changes);
    else
    {
        parallel::byteBuffer mine;
        parallel::pack(mine, changes.data(), changes.size());
        for (const parallel::byteBuffer& theirs : comm().allGather(mine))
        {
            std::vector<std::int64_t> their(theirs.size() / sizeof(std::int64_t));
            parallel::unpacker(theirs).read(their.data(), their.size());
            apply(their);
        }
    }
    started_ = true;
}

void overtopping::checkOnAWall(const particles& p) const
{
    if (crestWhere_.empty()) return;
    // The nearest wall particle, and the top of the wall within a spacing of the crest's x
    scalar nearest2 = std::numeric_limits<scalar>::max(), top = -std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] == particleType::fluid) continue;
        nearest2 = std::min(nearest2, (p.position[i] - crest_).squaredNorm());
        if (std::abs(p.position[i].x() - crest_.x()) <= l0_) top = std::max(top, p.position[i].y());
    }
    const scalar nearest = std::sqrt(comm().min(nearest2));
    top = comm().max(top);
    if (nearest <= l0_ * (1.0 + 1e-9)) return;
    std::ostringstream s;
    s << crestWhere_ << ": keyword 'crest': (" << crest_.x() << " " << crest_.y() << ") m is " << nearest / l0_
      << " l0 from the nearest wall particle";
    if (top > -std::numeric_limits<scalar>::max())
        s << "; the wall under it has its top particle at y = " << top << " m (its face half a spacing above)";
    else
        s << "; no wall stands within a spacing of x = " << crest_.x() << " m";
    s << "; expected the landward edge of a structure's crest, on its wall (system/particleDict)";
    throw inputError(s.str());
}

void overtopping::writeRow(std::ostream& os, const particles&, scalar time)
{
    const scalar span = time - lastRowTime_;
    const scalar rate = hasLastRow_ && span > 0.0 ? scalar(counted_ - countedAtLastRow_) * particleVolume_ / span : 0.0;
    os << "\t" << rate << "\t" << volume() << "\t" << counted_;
    countedAtLastRow_ = counted_;
    lastRowTime_ = time;
    hasLastRow_ = true;
}

std::string overtopping::state() const
{
    std::ostringstream s;
    s << "counted: [";
    bool first = true;
    for (std::size_t id = 0; id < isCounted_.size(); ++id)
    {
        if (!isCounted_[id]) continue;
        s << (first ? "" : ", ") << id;
        first = false;
    }
    s << "]";
    return s.str();
}

void overtopping::restoreState(const dictionary& d)
{
    const YAML::Node ids = d.node()["counted"];
    if (!ids || !ids.IsSequence()) d.fail("expected `counted: [particle ids]`");
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
        std::int64_t id = -1;
        try
        {
            id = ids[k].as<std::int64_t>();
        }
        catch (const YAML::Exception&)
        {
        }
        if (id < 0) d.fail("counted: entry " + std::to_string(k + 1) + " is not a particle id");
        reserve(id);
        if (!isCounted_[id]) ++counted_;
        isCounted_[id] = 1;
    }
    countedAtLastRow_ = counted_;
}

} // namespace mps::functionObjects
