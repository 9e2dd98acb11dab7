#include "parallel/particleDistribution.H"

#include "core/blowUp.H"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mps::parallel
{

particleDistribution::particleDistribution(communicator comm)
    : comm_(comm), sendTo_(comm.size()), receiveFirst_(comm.size(), 0), receiveCount_(comm.size(), 0)
{
}

void particleDistribution::ownAll(const particles& p)
{
    if (p.halo != 0) throw std::logic_error("particleDistribution::ownAll: the particles have halo copies");
    owned_ = p.size();
    haloSize_ = 0;
    for (auto& s : sendTo_) s.clear();
    std::fill(receiveCount_.begin(), receiveCount_.end(), 0);
}

void particleDistribution::dropHalo(particles& p)
{
    p.resize(p.owned());
    p.halo = 0;
    ownAll(p);
}

namespace
{

//- The particles `which` of p (nothing for none)
byteBuffer packParticles(const particles& p, const std::vector<std::int32_t>& which)
{
    byteBuffer out;
    if (which.empty()) return out;
    out.reserve(p.packedBytes(which.size()));
    p.pack(which, out);
    return out;
}

//- Append what packParticles wrote; returns the number appended
std::size_t appendParticles(particles& p, const byteBuffer& in)
{
    if (in.empty()) return 0;
    unpacker reader(in);
    return p.unpackAppend(reader);
}

} // namespace

std::size_t particleDistribution::migrate(particles& p)
{
    if (p.halo != 0) throw std::logic_error("particleDistribution::migrate: drop the halo first");
    ownAll(p);
    if (!comm_.parallel()) return 0;
    const int me = comm_.rank();
    std::vector<std::vector<std::int32_t>> leaving(comm_.size());
    std::vector<std::int32_t> staying;
    staying.reserve(owned_);
    std::string lost;
    for (std::size_t i = 0; i < owned_; ++i)
    {
        const int r = decomposition_.owner(p.position[i]);
        if (r < 0)
        {
            if (lost.empty())
            {
                std::ostringstream s;
                s << "particle " << p.id[i] << " (" << name(p.type[i]) << ") at (" << p.position[i].transpose()
                  << ") is in no sub-domain";
                lost = s.str();
            }
            continue;
        }
        if (r == me)
            staying.push_back(static_cast<std::int32_t>(i));
        else
            leaving[r].push_back(static_cast<std::int32_t>(i));
    }
    // A non-finite position: a blow-up, met by every rank together
    if (const std::string error = comm_.firstError(lost); !error.empty()) throw blowUp(error);
    std::vector<byteBuffer> out(comm_.size());
    std::size_t sent = 0;
    for (int r = 0; r < comm_.size(); ++r)
    {
        out[r] = packParticles(p, leaving[r]);
        sent += leaving[r].size();
    }
    const std::vector<byteBuffer> in = comm_.exchange(out);
    if (sent) p.permute(staying);
    for (int r = 0; r < comm_.size(); ++r) appendParticles(p, in[r]);
    ownAll(p);
    return sent;
}

void particleDistribution::buildHalo(particles& p, scalar width)
{
    if (p.halo != 0) throw std::logic_error("particleDistribution::buildHalo: drop the halo first");
    ownAll(p);
    if (!comm_.parallel()) return;
    const int me = comm_.rank();
    // How far each rank's particles are out of its box
    scalar outside2 = 0.0;
    for (std::size_t i = 0; i < owned_; ++i)
        outside2 = std::max(outside2, decomposition_.boxOf(me).squaredDistance(p.position[i]));
    const std::vector<scalar> outside = comm_.allGather(std::sqrt(outside2));
    const scalar widest = width + *std::max_element(outside.begin(), outside.end());
    std::vector<int> near;
    for (std::size_t i = 0; i < owned_; ++i)
    {
        decomposition_.ranksNear(p.position[i], widest, me, near);
        for (const int r : near)
        {
            const scalar reach = width + outside[r];
            if (decomposition_.boxOf(r).squaredDistance(p.position[i]) < reach * reach)
                sendTo_[r].push_back(static_cast<std::int32_t>(i));
        }
    }
    std::vector<byteBuffer> out(comm_.size());
    for (int r = 0; r < comm_.size(); ++r) out[r] = packParticles(p, sendTo_[r]);
    const std::vector<byteBuffer> in = comm_.exchange(out);
    for (int r = 0; r < comm_.size(); ++r)
    {
        receiveFirst_[r] = p.size();
        receiveCount_[r] = appendParticles(p, in[r]);
        haloSize_ += receiveCount_[r];
    }
    p.halo = haloSize_;
}

void particleDistribution::updateHalo(particles& p) const
{
    if (!comm_.parallel()) return;
    if (p.size() != owned_ + haloSize_ || p.halo != haloSize_)
        throw std::logic_error("particleDistribution::updateHalo: the particles are not in the layout of the halo");
    sendToCopies([&](const std::vector<std::int32_t>& which, byteBuffer& out) { p.pack(which, out); },
                 [&](std::size_t count) { return p.packedBytes(count); },
                 [&](unpacker& in, std::size_t first, std::size_t count) { p.unpack(in, first, count); });
}

std::vector<int> particleDistribution::haloNeighbours() const
{
    std::vector<int> ranks;
    for (int r = 0; r < comm_.size(); ++r)
        if (!sendTo_[r].empty() || receiveCount_[r] > 0) ranks.push_back(r);
    return ranks;
}

} // namespace mps::parallel
