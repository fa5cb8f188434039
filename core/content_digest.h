// A stable 128-bit digest of bytes (two FNV-1a 64 streams with different offsets), the one the
// on-disk caches name their files by. No dependency, the same on every run and machine. Not a
// cryptographic hash: each cache stores its full key and compares it, which guards against
// accidents, not against someone who plants files in the user's own cache folder.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace csgray {

struct ContentDigest {
    uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;

    void bytes(const void* p, size_t n) {
        const auto* c = static_cast<const unsigned char*>(p);
        for (size_t i = 0; i < n; ++i) {
            a = (a ^ c[i]) * 0x100000001b3ull;
            b = (b ^ c[i]) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
        }
    }
    void text(std::string_view s) { bytes(s.data(), s.size()); }
    template <class T>
    void value(const T& v) { bytes(&v, sizeof v); }
    std::string hex() const {
        char buf[33];
        std::snprintf(buf, sizeof buf, "%016llx%016llx", (unsigned long long)a, (unsigned long long)b);
        return buf;
    }
};

// The digest of one text, as a file name.
inline std::string content_digest_hex(std::string_view s) {
    ContentDigest d;
    d.text(s);
    return d.hex();
}

}  // namespace csgray
