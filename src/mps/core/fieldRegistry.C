#include "core/fieldRegistry.H"

#include <algorithm>

namespace mps
{

fieldRegistry::fieldRegistry(const fieldRegistry& other)
{
    for (const auto& e : other.entries_) entries_.push_back(e->clone());
}

fieldRegistry& fieldRegistry::operator=(const fieldRegistry& other)
{
    if (this == &other) return *this;
    // Fields of both keep their storage (only the values are copied); the rest follow other.
    std::vector<std::unique_ptr<entry>> result;
    for (const auto& theirs : other.entries_)
    {
        auto mine =
            std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e && e->name == theirs->name; });
        if (mine != entries_.end() && (*mine)->assign(*theirs))
            result.push_back(std::move(*mine));
        else
            result.push_back(theirs->clone());
    }
    entries_ = std::move(result);
    return *this;
}

fieldRegistry::entry* fieldRegistry::entryOf(const std::string& name) const
{
    for (const auto& e : entries_)
        if (e->name == name) return e.get();
    return nullptr;
}

void fieldRegistry::remove(const std::string& name)
{
    std::erase_if(entries_, [&](const auto& e) { return e->name == name; });
}

std::vector<std::string> fieldRegistry::writtenNames() const
{
    std::vector<std::string> names;
    for (const auto& e : entries_)
        if (e->options.written || e->options.restart) names.push_back(e->name);
    return names;
}

void fieldRegistry::visit(fieldVisitor& visitor) const
{
    for (const auto& e : entries_) e->accept(visitor);
}

void fieldRegistry::dropUnclaimed()
{
    std::erase_if(entries_, [](const auto& e) { return !e->claimed; });
}

void fieldRegistry::resize(std::size_t n)
{
    for (const auto& e : entries_) e->resize(n);
}

void fieldRegistry::appendZero()
{
    for (const auto& e : entries_) e->appendZero();
}

void fieldRegistry::permute(const std::vector<std::int32_t>& order)
{
    for (const auto& e : entries_) e->permute(order);
}

void fieldRegistry::pack(const std::vector<std::int32_t>& which, parallel::byteBuffer& out) const
{
    for (const auto& e : entries_) e->pack(which, out);
}

std::size_t fieldRegistry::packedBytesPerParticle() const
{
    std::size_t bytes = 0;
    for (const auto& e : entries_) bytes += e->valueBytes();
    return bytes;
}

void fieldRegistry::unpack(parallel::unpacker& in, std::size_t first, std::size_t count)
{
    for (const auto& e : entries_) e->unpack(in, first, count);
}

} // namespace mps
