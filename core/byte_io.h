// Plain values to and from byte strings in this machine's byte order: for data csgray writes and
// reads itself (the BRep worker's answer, the mesh cache) and for little-endian file formats on
// the little-endian machines csgray runs on (x86-64, aarch64). Reads are bounds-checked, so a
// truncated or damaged string is a false return, never an overrun.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace csgray {

template <class T>
void append_bytes(std::string& out, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

class ByteReader {
public:
    explicit ByteReader(const std::string& bytes, size_t start = 0) : bytes_(bytes), pos_(start) {}
    template <class T>
    bool get(T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (pos_ > bytes_.size() || bytes_.size() - pos_ < sizeof value) return false;
        std::memcpy(&value, bytes_.data() + pos_, sizeof value);
        pos_ += sizeof value;
        return true;
    }
    bool get_text(uint64_t n, std::string& text) {
        if (pos_ > bytes_.size() || bytes_.size() - pos_ < n) return false;
        text.assign(bytes_, pos_, n);
        pos_ += n;
        return true;
    }
    size_t remaining() const { return pos_ <= bytes_.size() ? bytes_.size() - pos_ : 0; }
    // Whether `count` items of `each` bytes can still follow (checked before allocating them).
    bool fits(uint64_t count, size_t each) const { return pos_ <= bytes_.size() && count <= (bytes_.size() - pos_) / each; }

private:
    const std::string& bytes_;
    size_t pos_ = 0;
};

}  // namespace csgray
