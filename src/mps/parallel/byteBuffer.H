/*---------------------------------------------------------------------------*\
Description
    Byte buffers for what ranks send each other (particles, halo copies):
    values appended by pack() and read back in the same order by unpacker.
    Only trivially copyable types; every rank runs the same build, so the
    layout is the same at both ends.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace mps::parallel
{

//- Bytes to one rank, or from one
using byteBuffer = std::vector<char>;

//- Append the bytes of a trivially copyable value or array to a buffer
template <class T> void pack(byteBuffer& out, const T* values, std::size_t count)
{
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = out.size();
    out.resize(at + count * sizeof(T));
    if (count) std::memcpy(out.data() + at, values, count * sizeof(T));
}
template <class T> void pack(byteBuffer& out, const T& value) { pack(out, &value, 1); }

//- Reads back what pack wrote, in the same order; a read past the end is a std::logic_error
class unpacker
{
public:
    explicit unpacker(const byteBuffer& in) : in_(in) {}
    template <class T> void read(T* values, std::size_t count)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        take(values, count * sizeof(T));
    }
    template <class T> T read()
    {
        T value;
        read(&value, 1);
        return value;
    }
    bool done() const { return at_ == in_.size(); }

private:
    void take(void* to, std::size_t bytes)
    {
        if (at_ + bytes > in_.size())
            throw std::logic_error("unpacker: read past the end of a buffer of " + std::to_string(in_.size())
                                   + " bytes");
        if (bytes) std::memcpy(to, in_.data() + at_, bytes);
        at_ += bytes;
    }
    const byteBuffer& in_;
    std::size_t at_ = 0;
};

} // namespace mps::parallel
