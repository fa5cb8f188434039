#include "ground_truth/mesh_cache.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"
#include "core/byte_io.h"

namespace csgray::ground_truth {

namespace {

constexpr char kMagic[8] = {'c', 's', 'g', 'r', 'm', 's', 'h', '1'};


}  // namespace

bool read_cached_mesh(const std::string& path, EvaluatedMesh& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) return false;
    ByteReader r(data, sizeof kMagic);
    uint64_t nv = 0, nt = 0;
    EvaluatedMesh m;
    if (!r.get(nv) || !r.get(nt) || !r.get(m.volume) || !r.get(m.chord_error)) return false;
    // Sizes must match the file exactly: a truncated or padded file is not trusted.
    if (r.remaining() != nv * sizeof(Vec3) + nt * (sizeof(std::array<uint32_t, 3>) + sizeof(int32_t))) return false;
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
    m.from_cache = true;
    m.cache_file = path;
    out = std::move(m);
    return true;
}

Status write_cached_mesh(const std::string& path, const EvaluatedMesh& m) {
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
    return write_file_atomically(path, out);
}

}  // namespace csgray::ground_truth
