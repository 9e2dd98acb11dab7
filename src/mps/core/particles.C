#include "core/particles.H"

#include <algorithm>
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

std::size_t particles::count(particleType t) const
{
    return static_cast<std::size_t>(std::count(type.begin(), type.end(), t));
}

} // namespace mps
