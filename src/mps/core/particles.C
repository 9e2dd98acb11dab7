#include "core/particles.H"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace mps
{

void particles::resize(std::size_t n)
{
    fields.resize(n);
    position.resize(n, vector::Zero());
    velocity.resize(n, vector::Zero());
    pressure.resize(n, 0.0);
    numberDensity.resize(n, 0.0);
    type.resize(n, particleType::fluid);
    freeSurface.resize(n, 0);
    id.resize(n, 0);
    region.resize(n, 0);
}

void particles::append(const vector& x, particleType t, std::int64_t identity, std::int32_t regionIndex)
{
    position.push_back(x);
    velocity.push_back(vector::Zero());
    pressure.push_back(0.0);
    numberDensity.push_back(0.0);
    type.push_back(t);
    freeSurface.push_back(0);
    id.push_back(identity);
    region.push_back(regionIndex);
    fields.appendZero();
}

namespace
{
template <class T> void permuteField(std::vector<T>& field, const std::vector<std::int32_t>& order)
{
    std::vector<T> old(field);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        field[k] = old[order[k]];
    }
    field.resize(order.size());
}
} // namespace

void particles::permute(const std::vector<std::int32_t>& order)
{
    permuteField(position, order);
    permuteField(velocity, order);
    permuteField(pressure, order);
    permuteField(numberDensity, order);
    permuteField(type, order);
    permuteField(freeSurface, order);
    permuteField(id, order);
    permuteField(region, order);
    fields.permute(order);
}

void particles::pack(const std::vector<std::int32_t>& which, parallel::byteBuffer& out) const
{
    parallel::pack(out, static_cast<std::uint32_t>(which.size()));
    parallel::pack(out, static_cast<std::uint32_t>(fields.fieldCount()));
    packValues(position, which, out);
    packValues(velocity, which, out);
    packValues(pressure, which, out);
    packValues(numberDensity, which, out);
    packValues(type, which, out);
    packValues(freeSurface, which, out);
    packValues(id, which, out);
    packValues(region, which, out);
    fields.pack(which, out);
}

namespace
{

//- The header pack wrote: the number of particles, checked against the fields this side has
std::size_t readHeader(parallel::unpacker& in, const fieldRegistry& fields)
{
    const auto packed = in.read<std::uint32_t>();
    const auto fieldCount = in.read<std::uint32_t>();
    if (fieldCount != fields.fieldCount())
    {
        throw std::logic_error("particles::unpack: particles of " + std::to_string(fieldCount)
                               + " registered fields sent, " + std::to_string(fields.fieldCount()) + " expected");
    }
    return packed;
}

//- The values pack wrote after its header, over the particles [first, first + count)
void unpackFields(particles& p, parallel::unpacker& in, std::size_t first, std::size_t count)
{
    unpackValues(in, p.position, first, count);
    unpackValues(in, p.velocity, first, count);
    unpackValues(in, p.pressure, first, count);
    unpackValues(in, p.numberDensity, first, count);
    unpackValues(in, p.type, first, count);
    unpackValues(in, p.freeSurface, first, count);
    unpackValues(in, p.id, first, count);
    unpackValues(in, p.region, first, count);
    p.fields.unpack(in, first, count);
}

} // namespace

void particles::unpack(parallel::unpacker& in, std::size_t first, std::size_t count)
{
    if (const std::size_t packed = readHeader(in, fields); packed != count)
    {
        throw std::logic_error("particles::unpack: " + std::to_string(packed) + " particles sent, "
                               + std::to_string(count) + " expected");
    }
    unpackFields(*this, in, first, count);
}

std::size_t particles::unpackAppend(parallel::unpacker& in)
{
    const std::size_t count = readHeader(in, fields);
    const std::size_t first = size();
    resize(first + count);
    unpackFields(*this, in, first, count);
    return count;
}

std::size_t particles::packedBytes(std::size_t count) const
{
    const std::size_t core = packedSize<vector>() * 2 + packedSize<scalar>() * 2 + packedSize<particleType>()
                             + packedSize<std::uint8_t>() + packedSize<std::int64_t>() + packedSize<std::int32_t>();
    return 2 * sizeof(std::uint32_t) + count * (core + fields.packedBytesPerParticle());
}

std::size_t particles::count(particleType t) const
{
    return static_cast<std::size_t>(std::count(type.begin(), type.begin() + std::ptrdiff_t(owned()), t));
}

std::int32_t particles::regionIndex(const std::string& name) const
{
    const auto it = std::find(regionNames.begin(), regionNames.end(), name);
    return it == regionNames.end() ? -1 : std::int32_t(it - regionNames.begin());
}

std::string particles::regionList() const
{
    std::string names;
    for (const std::string& n : regionNames) names += " " + n;
    return names;
}

} // namespace mps
