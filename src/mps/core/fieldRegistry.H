/*---------------------------------------------------------------------------*\
Class
    mps::fieldRegistry

Description
    The per-particle fields beyond the core ones (position, velocity,
    pressure, ...): each is one contiguous array with a name, added by the
    model that needs it in one line,

        std::vector<vector>& shift = p.addField<vector>("shift", {.written = true, .restart = true});

    and from then on kept in step with the particles: resized, appended to,
    reordered and dropped with them, copied with them, written to the
    particle files (`written`: an optional output field, which controlDict
    writeFields may leave out; `restart`: written always and read back on a
    restart) and read back from them.

    A field's storage stays where it is for the life of the registry (a
    copy assigned over it copies the values into it), but a model should
    look its fields up where it uses them rather than keep references.

    The value types are those a particle file can hold: flags
    (std::uint8_t), integers (std::int32_t, std::int64_t), scalars and
    vectors; fieldVisitor sees each field with its type.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"
#include "parallel/byteBuffer.H"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace mps
{

//- How a registered field is written
struct fieldOptions
{
    //- An output field of the particle files (writeFields may leave it out)
    bool written = true;
    //- Part of the state: always written, read back on a restart (else it starts at zero)
    bool restart = false;
};

//- Sees every field of a registry with its type (the particle files, the CSV export)
class fieldVisitor
{
public:
    virtual ~fieldVisitor() = default;
    virtual void visit(const std::string& name, const fieldOptions& options,
                       const std::vector<std::uint8_t>& values) = 0;
    virtual void visit(const std::string& name, const fieldOptions& options,
                       const std::vector<std::int32_t>& values) = 0;
    virtual void visit(const std::string& name, const fieldOptions& options,
                       const std::vector<std::int64_t>& values) = 0;
    virtual void visit(const std::string& name, const fieldOptions& options, const std::vector<scalar>& values) = 0;
    virtual void visit(const std::string& name, const fieldOptions& options, const std::vector<vector>& values) = 0;
};

//- The zero of a field's value type (Eigen's vectors are not zeroed by T{})
template <class T> T zeroOf()
{
    if constexpr (std::is_arithmetic_v<T>)
        return T(0);
    else
        return T::Zero();
}

//- The bytes one value packs into
template <class T> constexpr std::size_t packedSize()
{
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
        return sizeof(T);
    else
        return T::SizeAtCompileTime * sizeof(typename T::Scalar);
}

//- The values of the particles `which`, appended to a buffer (a vector as its nDim scalars: Eigen's
//  vectors are not trivially copyable, their storage is)
template <class T>
void packValues(const std::vector<T>& values, const std::vector<std::int32_t>& which, parallel::byteBuffer& out)
{
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
    {
        const std::size_t at = out.size();
        out.resize(at + which.size() * sizeof(T));
        T* to = reinterpret_cast<T*>(out.data() + at);
        for (std::size_t k = 0; k < which.size(); ++k) std::memcpy(to + k, &values[which[k]], sizeof(T));
    }
    else
    {
        using element = typename T::Scalar;
        constexpr std::size_t n = T::SizeAtCompileTime;
        const std::size_t at = out.size();
        out.resize(at + which.size() * n * sizeof(element));
        char* to = out.data() + at;
        for (std::size_t k = 0; k < which.size(); ++k)
            std::memcpy(to + k * n * sizeof(element), values[which[k]].data(), n * sizeof(element));
    }
}

//- Read back what packValues wrote into values[first, first + count)
template <class T>
void unpackValues(parallel::unpacker& in, std::vector<T>& values, std::size_t first, std::size_t count)
{
    if (first + count > values.size()) throw std::logic_error("unpackValues: past the end of a field");
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>)
        in.read(values.data() + first, count);
    else
        for (std::size_t k = 0; k < count; ++k) in.read(values[first + k].data(), T::SizeAtCompileTime);
}

class fieldRegistry
{
public:
    fieldRegistry() = default;
    fieldRegistry(const fieldRegistry& other);
    fieldRegistry& operator=(const fieldRegistry& other);
    fieldRegistry(fieldRegistry&&) noexcept = default;
    fieldRegistry& operator=(fieldRegistry&&) noexcept = default;

    //- Add the field `name` of n values, or take it over if it is there (read from a file): a
    //  restart field keeps its values, any other starts at zero. A field of that name with
    //  another value type is a std::logic_error.
    template <class T> std::vector<T>& add(const std::string& name, std::size_t n, fieldOptions options = {});

    //- A field read from a particle file, kept until a model adds it (then it is the model's) or
    //  dropUnclaimed() is called
    template <class T> std::vector<T>& addFromFile(const std::string& name, std::size_t n, fieldOptions options);

    //- Remove the field (nothing when absent)
    void remove(const std::string& name);

    //- The field `name`; std::logic_error when it is absent or of another type
    template <class T> std::vector<T>& get(const std::string& name);
    template <class T> const std::vector<T>& get(const std::string& name) const;

    //- The field `name`, or null when it is absent (or of another type)
    template <class T> const std::vector<T>* find(const std::string& name) const;

    bool found(const std::string& name) const { return entryOf(name) != nullptr; }

    //- The names of the fields that particle files carry (written or restart), in order
    std::vector<std::string> writtenNames() const;

    //- Every field, in the order they were added
    void visit(fieldVisitor& visitor) const;

    //- Fields read from a file that no model has added since: dropped (a case that no longer
    //  computes them does not write them on)
    void dropUnclaimed();

    // Kept in step with the particles
    void resize(std::size_t n);
    void appendZero();
    void permute(const std::vector<std::int32_t>& order);

    // For the particles that go to another rank (parallel/particleDistribution): every field's
    // values of the particles `which`, appended to out; and read back over [first, first + count)
    // of a registry with the same fields in the same order (every rank adds them alike)
    void pack(const std::vector<std::int32_t>& which, parallel::byteBuffer& out) const;
    void unpack(parallel::unpacker& in, std::size_t first, std::size_t count);
    std::size_t fieldCount() const { return entries_.size(); }
    //- The bytes pack() writes a particle
    std::size_t packedBytesPerParticle() const;

private:
    struct entry
    {
        virtual ~entry() = default;
        virtual std::unique_ptr<entry> clone() const = 0;
        //- Assign from an entry of the same type; false when the type differs
        virtual bool assign(const entry& other) = 0;
        virtual void resize(std::size_t n) = 0;
        virtual void appendZero() = 0;
        virtual void permute(const std::vector<std::int32_t>& order) = 0;
        virtual void zero() = 0;
        virtual void pack(const std::vector<std::int32_t>& which, parallel::byteBuffer& out) const = 0;
        virtual void unpack(parallel::unpacker& in, std::size_t first, std::size_t count) = 0;
        virtual std::size_t valueBytes() const = 0;
        virtual void accept(fieldVisitor& visitor) const = 0;
        std::string name;
        fieldOptions options;
        //- Added by a model (not only read from a file)
        bool claimed = true;
    };

    template <class T> struct typedEntry : entry
    {
        std::vector<T> values;
        std::unique_ptr<entry> clone() const override { return std::make_unique<typedEntry>(*this); }
        bool assign(const entry& other) override
        {
            const auto* same = dynamic_cast<const typedEntry*>(&other);
            if (!same) return false;
            values = same->values;
            options = same->options;
            claimed = same->claimed;
            return true;
        }
        void resize(std::size_t n) override { values.resize(n, zeroOf<T>()); }
        void appendZero() override { values.push_back(zeroOf<T>()); }
        void permute(const std::vector<std::int32_t>& order) override
        {
            const std::vector<T> old(values);
            values.resize(order.size());
            for (std::size_t k = 0; k < order.size(); ++k) values[k] = old[order[k]];
        }
        void zero() override { std::fill(values.begin(), values.end(), zeroOf<T>()); }
        void pack(const std::vector<std::int32_t>& which, parallel::byteBuffer& out) const override
        {
            packValues(values, which, out);
        }
        void unpack(parallel::unpacker& in, std::size_t first, std::size_t count) override
        {
            unpackValues(in, values, first, count);
        }
        std::size_t valueBytes() const override { return packedSize<T>(); }
        void accept(fieldVisitor& visitor) const override { visitor.visit(name, options, values); }
    };

    entry* entryOf(const std::string& name) const;

    std::vector<std::unique_ptr<entry>> entries_;
};

// * * * * * * * * * * * * * * * * templates * * * * * * * * * * * * * * * //

template <class T> std::vector<T>& fieldRegistry::add(const std::string& name, std::size_t n, fieldOptions options)
{
    if (entry* e = entryOf(name))
    {
        auto* typed = dynamic_cast<typedEntry<T>*>(e);
        if (!typed) throw std::logic_error("particle field '" + name + "' exists with another value type");
        typed->resize(n);
        if (!options.restart) typed->zero();
        typed->options = options;
        typed->claimed = true;
        return typed->values;
    }
    auto e = std::make_unique<typedEntry<T>>();
    e->name = name;
    e->options = options;
    e->values.assign(n, zeroOf<T>());
    std::vector<T>& values = e->values;
    entries_.push_back(std::move(e));
    return values;
}

template <class T>
std::vector<T>& fieldRegistry::addFromFile(const std::string& name, std::size_t n, fieldOptions options)
{
    std::vector<T>& values = add<T>(name, n, options);
    entryOf(name)->claimed = false;
    return values;
}

template <class T> std::vector<T>& fieldRegistry::get(const std::string& name)
{
    auto* typed = dynamic_cast<typedEntry<T>*>(entryOf(name));
    if (!typed) throw std::logic_error("no particle field '" + name + "' of this value type");
    return typed->values;
}

template <class T> const std::vector<T>& fieldRegistry::get(const std::string& name) const
{
    return const_cast<fieldRegistry*>(this)->get<T>(name);
}

template <class T> const std::vector<T>* fieldRegistry::find(const std::string& name) const
{
    auto* typed = dynamic_cast<typedEntry<T>*>(entryOf(name));
    return typed ? &typed->values : nullptr;
}

} // namespace mps
