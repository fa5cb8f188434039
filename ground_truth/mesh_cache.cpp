#include "ground_truth/mesh_cache.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"
#include "core/byte_io.h"

namespace csgray::ground_truth {

namespace {

constexpr char kMagic[8] = {'c', 's', 'g', 'r', 'm', 's', 'h', '2'};  // 2: warnings follow the leaf ids


}  // namespace

bool read_cached_mesh(const std::string& path, const Tree& tree, EvaluatedMesh& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) return false;
    ByteReader r(data, sizeof kMagic);
    uint64_t nv = 0, nt = 0;
    EvaluatedMesh m;
    if (!r.get(nv) || !r.get(nt) || !r.get(m.volume) || !r.get(m.chord_error)) return false;
    // Sizes must match the file exactly: a truncated or padded file is not trusted.
    if (!r.fits(nv, sizeof(Vec3)) || !r.fits(nt, sizeof(std::array<uint32_t, 3>) + sizeof(int32_t)) ||
        r.remaining() < nv * sizeof(Vec3) + nt * (sizeof(std::array<uint32_t, 3>) + sizeof(int32_t)))
        return false;
    m.mesh.vertices.resize(nv);
    m.mesh.triangles.resize(nt);
    m.face_leaf.resize(nt);
    for (Vec3& v : m.mesh.vertices) r.get(v);
    for (auto& t : m.mesh.triangles) {
        r.get(t);
        for (uint32_t i : t)
            if (i >= nv) return false;
    }
    for (int32_t& id : m.face_leaf) r.get(id);
    uint64_t nw = 0;
    if (!r.get(nw) || !r.fits(nw, sizeof(uint8_t) + sizeof(int32_t) + sizeof(uint64_t))) return false;
    for (uint64_t i = 0; i < nw; ++i) {
        uint8_t severity = 0;
        int32_t leaf = -1;
        uint64_t length = 0;
        Diagnostic d;
        if (!r.get(severity) || !r.get(leaf) || !r.get(length) || !r.get_text(length, d.message)) return false;
        d.severity = severity ? Diagnostic::Severity::Note : Diagnostic::Severity::Warning;
        for (const Primitive& p : tree.primitives)
            if (leaf >= 0 && p.input_index == uint32_t(leaf)) {
                d.where = p.where;
                break;
            }
        m.warnings.push_back(std::move(d));
    }
    if (r.remaining() != 0) return false;
    m.from_cache = true;
    m.cache_file = path;
    out = std::move(m);
    return true;
}

Status write_cached_mesh(const std::string& path, const EvaluatedMesh& m, const std::vector<int32_t>& warning_leaf) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    if (ec) return Status::error({path, 0, 0, {}}, "cannot create the cache folder: " + ec.message());
    std::string out(kMagic, sizeof kMagic);
    append_bytes(out, uint64_t(m.mesh.vertices.size()));
    append_bytes(out, uint64_t(m.mesh.triangles.size()));
    append_bytes(out, m.volume);
    append_bytes(out, m.chord_error);
    for (const Vec3& v : m.mesh.vertices) append_bytes(out, v);
    for (const auto& t : m.mesh.triangles) append_bytes(out, t);
    for (int32_t id : m.face_leaf) append_bytes(out, id);
    append_bytes(out, uint64_t(m.warnings.size()));
    for (size_t i = 0; i < m.warnings.size(); ++i) {
        append_bytes(out, uint8_t(m.warnings[i].severity == Diagnostic::Severity::Note));
        append_bytes(out, i < warning_leaf.size() ? warning_leaf[i] : int32_t(-1));
        append_bytes(out, uint64_t(m.warnings[i].message.size()));
        out += m.warnings[i].message;
    }
    return write_file_atomically(path, out);
}

}  // namespace csgray::ground_truth
