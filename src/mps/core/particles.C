#include "core/particles.H"

#include <algorithm>
#include <type_traits>

namespace mps
{

namespace
{
template <class T> void resizeIfUsed(std::vector<T>& field, std::size_t n, const T& value)
{
    if (!field.empty()) field.resize(n, value);
}
template <class T> void appendIfUsed(std::vector<T>& field, const T& value)
{
    if (!field.empty()) field.push_back(value);
}
} // namespace

void particles::resize(std::size_t n)
{
    resizeIfUsed(surfaceLayer, n, std::uint8_t(0));
    resizeIfUsed(spray, n, std::uint8_t(0));
    resizeIfUsed(curvature, n, 0.0);
    resizeIfUsed(normal, n, vector(vector::Zero()));
    resizeIfUsed(surfaceTension, n, vector(vector::Zero()));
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
    appendIfUsed(surfaceLayer, std::uint8_t(0));
    appendIfUsed(spray, std::uint8_t(0));
    appendIfUsed(curvature, 0.0);
    appendIfUsed(normal, vector(vector::Zero()));
    appendIfUsed(surfaceTension, vector(vector::Zero()));
}

void particles::enableSurfaceFields(bool withLayer, bool withSurfaceTension, bool withSpray)
{
    const std::size_t n = size();
    auto use = [n](auto& field, bool on, auto value)
    {
        if (on)
            field.assign(n, value);
        else
            std::vector<std::decay_t<decltype(field[0])>>().swap(field);
    };
    use(surfaceLayer, withLayer || withSurfaceTension, std::uint8_t(0));
    use(curvature, withSurfaceTension, 0.0);
    use(normal, withSurfaceTension, vector(vector::Zero()));
    use(surfaceTension, withSurfaceTension, vector(vector::Zero()));
    use(spray, withSpray, std::uint8_t(0));
}

namespace
{
template <class T> void permuteField(std::vector<T>& field, const std::vector<std::int32_t>& order)
{
    if (field.empty()) return; // an optional field not in use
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
    permuteField(surfaceLayer, order);
    permuteField(spray, order);
    permuteField(curvature, order);
    permuteField(normal, order);
    permuteField(surfaceTension, order);
}

std::size_t particles::count(particleType t) const
{
    return static_cast<std::size_t>(std::count(type.begin(), type.end(), t));
}

} // namespace mps
