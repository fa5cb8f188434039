#include "ground_truth/mesh_cache.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/atomic_file.h"

namespace csgray::ground_truth {

namespace {

constexpr char kMagic[8] = {'c', 's', 'g', 'r', 'm', 's', 'h', '1'};

template <class T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct Reader {
    const std::string& data;
    size_t at = 0;
    template <class T>
    bool get(T& v) {
        if (data.size() - at < sizeof v) return false;
        std::memcpy(&v, data.data() + at, sizeof v);
        at += sizeof v;
        return true;
    }
};

}  // namespace

bool read_cached_mesh(const std::string& path, EvaluatedMesh& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) return false;
    Reader r{data, sizeof kMagic};
    uint64_t nv = 0, nt = 0;
    EvaluatedMesh m;
    if (!r.get(nv) || !r.get(nt) || !r.get(m.volume) || !r.get(m.chord_error)) return false;
    // Sizes must match the file exactly: a truncated or padded file is not trusted.
    if (data.size() - r.at != nv * sizeof(Vec3) + nt * (sizeof(std::array<uint32_t, 3>) + sizeof(int32_t))) return false;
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
    put(out, uint64_t(m.mesh.vertices.size()));
    put(out, uint64_t(m.mesh.triangles.size()));
    put(out, m.volume);
    put(out, m.chord_error);
    for (const Vec3& v : m.mesh.vertices) put(out, v);
    for (const auto& t : m.mesh.triangles) put(out, t);
    for (int32_t id : m.face_leaf) put(out, id);
    return write_file_atomically(path, out);
}

}  // namespace csgray::ground_truth
