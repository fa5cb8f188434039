#include "importers/openscad/subtree_disk_cache.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/cache_file.h"
#include "core/content_digest.h"

namespace csgray::openscad {

namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'C', 'S', 'G', 'S', 'U', 'B', '0', '1'};
// An entry bigger than this is not read back (a damaged length must not allocate gigabytes).
constexpr uint64_t kMaxEntryBytes = uint64_t(1) << 32;

std::string file_name(const std::string& key) { return content_digest_hex(key); }

class Writer {
public:
    void u64(uint64_t v) { bytes_.append(reinterpret_cast<const char*>(&v), 8); }
    void f64(double v) { bytes_.append(reinterpret_cast<const char*>(&v), 8); }
    void text(const std::string& s) {
        u64(s.size());
        bytes_ += s;
    }
    std::string bytes_;
};

class Reader {
public:
    explicit Reader(const std::string& bytes) : bytes_(bytes) {}
    bool u64(uint64_t& v) { return take(&v, 8); }
    bool f64(double& v) { return take(&v, 8); }
    bool text(std::string& s) {
        uint64_t n = 0;
        if (!u64(n) || n > bytes_.size() - at_) return false;
        s.assign(bytes_, at_, n);
        at_ += n;
        return true;
    }
    // A count of items of `item_bytes` each that must fit in what is left.
    bool count(uint64_t& n, uint64_t item_bytes) { return u64(n) && n <= (bytes_.size() - at_) / item_bytes; }

private:
    bool take(void* out, size_t n) {
        if (bytes_.size() - at_ < n) return false;
        std::memcpy(out, bytes_.data() + at_, n);
        at_ += n;
        return true;
    }
    const std::string& bytes_;
    size_t at_ = 0;
};

}  // namespace

bool load_cached_subtree(const std::string& dir, const std::string& key, DiskCachedSubtree& out) {
    if (dir.empty()) return false;
    std::ifstream f(fs::path(dir) / file_name(key), std::ios::binary);
    if (!f) return false;
    std::error_code ec;
    const auto size = fs::file_size(fs::path(dir) / file_name(key), ec);
    if (ec || size > kMaxEntryBytes) return false;
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return false;
    const std::string body = bytes.substr(sizeof kMagic);
    Reader r(body);
    std::string stored_key;
    uint64_t kind = 0, flags = 0, n = 0;
    DiskCachedSubtree e;
    if (!r.text(stored_key) || stored_key != key || !r.u64(kind) || kind > 2 || !r.u64(flags) ||
        !r.text(e.fallback_reason) || !r.count(n, 8))
        return false;
    e.result.kind = EvaluatedSubtree::Kind(kind);
    e.two_d = flags & 1;
    e.by_openscad = flags & 2;
    for (uint64_t i = 0; i < n; ++i) {
        SourceLocation where;
        std::string message;
        uint64_t line = 0, col = 0, severity = 0;
        if (!r.u64(severity) || !r.text(where.file) || !r.u64(line) || !r.u64(col) || !r.text(message)) return false;
        where.line = int(line), where.column = int(col);
        e.warnings.push_back(severity ? Diagnostic::note(where, message) : Diagnostic::warning(where, message));
    }
    if (!r.count(n, 16)) return false;
    for (uint64_t p = 0; p < n; ++p) {
        TriangleMesh m;
        uint64_t vertices = 0, triangles = 0;
        if (!r.count(vertices, 24)) return false;
        m.vertices.resize(vertices);
        for (Vec3& v : m.vertices)
            if (!r.f64(v.x) || !r.f64(v.y) || !r.f64(v.z)) return false;
        if (!r.count(triangles, 24)) return false;
        m.triangles.resize(triangles);
        for (auto& t : m.triangles)
            for (uint32_t& k : t) {
                uint64_t x = 0;
                if (!r.u64(x) || x >= vertices) return false;
                k = uint32_t(x);
            }
        e.result.parts.push_back(std::move(m));
    }
    out = std::move(e);
    return true;
}

void store_cached_subtree(const std::string& dir, const std::string& key, const DiskCachedSubtree& e) {
    if (dir.empty()) return;
    Writer w;
    w.text(key);
    w.u64(uint64_t(e.result.kind));
    w.u64((e.two_d ? 1 : 0) | (e.by_openscad ? 2 : 0));
    w.text(e.fallback_reason);
    w.u64(e.warnings.size());
    for (const Diagnostic& d : e.warnings) {
        w.u64(d.severity == Diagnostic::Severity::Note ? 1 : 0);
        w.text(d.where.file);
        w.u64(uint64_t(d.where.line));
        w.u64(uint64_t(d.where.column));
        w.text(d.message);
    }
    w.u64(e.result.parts.size());
    for (const TriangleMesh& m : e.result.parts) {
        w.u64(m.vertices.size());
        for (const Vec3& v : m.vertices) w.f64(v.x), w.f64(v.y), w.f64(v.z);
        w.u64(m.triangles.size());
        for (const auto& t : m.triangles) w.u64(t[0]), w.u64(t[1]), w.u64(t[2]);
    }
    store_cache_file(dir, file_name(key), std::string(kMagic, sizeof kMagic) + w.bytes_);
}

}  // namespace csgray::openscad
