/*---------------------------------------------------------------------------*\
Class
    mps::parallel::particleDistribution

Description
    The particles of one rank in a run over several: the ones it owns, first,
    then halo copies of the other ranks' particles near its box, so that
    every neighbour sum over an owned particle finds all its neighbours on
    this rank:

        particles [0, owned())           this rank's (in its box)
        particles [owned(), size())      copies, grouped by the rank that owns them

    When the neighbour lists are built again (a particle moved half the
    skin), the copies are dropped, owned particles that left the box
    migrate() to their new owner (at the start of a step), and buildHalo()
    copies again every owned particle within the list radius and the skin of
    another rank's box. A rank whose particles are out of its box by up to d
    (the lists rebuilt within a step, without migration) gets the copies
    within that width plus d, so that the copies still hold every particle
    within the width of every owned one.
    Between rebuilds updateHalo() sends the owners' values to the copies
    (all fields, or one), over the lists buildHalo made; a copy's own value
    is never used where it differs from its owner's.

    With one rank (a serial run) there are no copies and every call is a
    no-op.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fieldRegistry.H"
#include "core/particles.H"
#include "parallel/communicator.H"
#include "parallel/domainDecomposition.H"

#include <cstdint>
#include <vector>

namespace mps::parallel
{

class particleDistribution
{
public:
    explicit particleDistribution(communicator comm = communicator::world());

    const communicator& comm() const { return comm_; }
    const domainDecomposition& decomposition() const { return decomposition_; }
    void setDecomposition(domainDecomposition d) { decomposition_ = std::move(d); }

    //- The particles this rank owns, when the halo was built: [0, owned()) (p.owned() is the
    //  particles' own count)
    std::size_t owned() const { return owned_; }
    //- Copies held then: [owned(), owned() + haloSize())
    std::size_t haloSize() const { return haloSize_; }
    //- The particles p holds are all its own (a serial run, a start from a file)
    void ownAll(const particles& p);

    //- Drop the halo copies (p.halo of them)
    void dropHalo(particles& p);
    //- Send the owned particles outside this rank's box to the ranks that own them (collective;
    //  the halo must be dropped first); what arrives is appended. Returns the particles sent.
    //  A particle in no box (a non-finite position) is a blowUp naming it, on every rank.
    std::size_t migrate(particles& p);
    //- Append copies of the other ranks' particles within width of every particle of this rank
    //  (collective): those within width of its box, and more for a rank whose particles are out of
    //  their box
    void buildHalo(particles& p, scalar width);
    //- The copies' fields, all of them, from their owners (collective)
    void updateHalo(particles& p) const;
    //- One array of a value a particle (core or not), from the owners to the copies (collective)
    template <class T> void updateHalo(std::vector<T>& values) const;

    //- The ranks this rank sends copies to, and receives them from
    std::vector<int> haloNeighbours() const;
    //- The number of owned particles over all ranks
    std::int64_t totalOwned() const { return comm_.sum(static_cast<std::int64_t>(owned_)); }

private:
    //- The owners' values to the copies over the lists buildHalo made: pack(which, out) appends
    //  the values of the particles `which`, bytes(n) is what n of them take, unpack(in, first, n)
    //  reads n of them over [first, first + n)
    template <class Pack, class Bytes, class Unpack>
    void sendToCopies(Pack&& pack, Bytes&& bytes, Unpack&& unpack) const;

    communicator comm_;
    domainDecomposition decomposition_;
    std::size_t owned_ = 0;
    std::size_t haloSize_ = 0;
    //- For each rank, the owned particles copied to it
    std::vector<std::vector<std::int32_t>> sendTo_;
    //- For each rank, the first copy from it and how many
    std::vector<std::size_t> receiveFirst_;
    std::vector<std::size_t> receiveCount_;
};

template <class Pack, class Bytes, class Unpack>
void particleDistribution::sendToCopies(Pack&& pack, Bytes&& bytes, Unpack&& unpack) const
{
    std::vector<byteBuffer> out(comm_.size());
    std::vector<std::int64_t> inSize(comm_.size(), 0);
    for (int r = 0; r < comm_.size(); ++r)
    {
        if (!sendTo_[r].empty())
        {
            out[r].reserve(bytes(sendTo_[r].size()));
            pack(sendTo_[r], out[r]);
        }
        inSize[r] = static_cast<std::int64_t>(receiveCount_[r] ? bytes(receiveCount_[r]) : 0);
    }
    const std::vector<byteBuffer> in = comm_.exchange(out, inSize);
    for (int r = 0; r < comm_.size(); ++r)
    {
        if (receiveCount_[r] == 0) continue;
        unpacker reader(in[r]);
        unpack(reader, receiveFirst_[r], receiveCount_[r]);
    }
}

template <class T> void particleDistribution::updateHalo(std::vector<T>& values) const
{
    if (!comm_.parallel()) return;
    if (values.size() != owned_ + haloSize_)
        throw std::logic_error("particleDistribution::updateHalo: an array not in the layout of the halo");
    sendToCopies([&](const std::vector<std::int32_t>& which, byteBuffer& out) { packValues(values, which, out); },
                 [](std::size_t count) { return count * packedSize<T>(); },
                 [&](unpacker& in, std::size_t first, std::size_t count) { unpackValues(in, values, first, count); });
}

} // namespace mps::parallel
