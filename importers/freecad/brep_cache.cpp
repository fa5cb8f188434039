#include "importers/freecad/brep_cache.h"

#include <unistd.h>

#include <Standard_Version.hxx>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/cache_file.h"
#include "core/content_digest.h"
#include "importers/freecad/brep_worker.h"

namespace csgray::freecad {

namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'C', 'S', 'G', 'B', 'R', 'P', '0', '1'};
// Bump when brep_to_mesh_in_process or the answer's byte form changes, so old files stop matching.
constexpr uint32_t kVersion = 2;  // 2: the OCCT face of each triangle
// An entry bigger than this is not read back (a damaged file must not allocate gigabytes).
constexpr uint64_t kMaxEntryBytes = uint64_t(1) << 32;


}  // namespace

std::string brep_cache_key(const std::string& brep, bool binary, const BrepMeshOptions& options) {
    ContentDigest d;
    d.value(kVersion);
    d.value(uint32_t(OCC_VERSION_HEX));
    d.value(uint8_t(binary));
    d.value(uint8_t(options.tessellate));
    d.value(uint8_t(options.tessellate && options.measure_volume));
    if (options.tessellate) d.value(options.tolerance.deviation), d.value(options.tolerance.angular_deflection);
    d.value(uint64_t(brep.size()));
    d.bytes(brep.data(), brep.size());
    return d.hex();
}

bool load_cached_brep(const std::string& dir, const std::string& key, const SourceLocation& where,
                      TriangleMesh& mesh, BrepInfo& info) {
    if (dir.empty()) return false;
    const fs::path path = fs::path(dir) / (key + ".brepmesh");
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec || size > kMaxEntryBytes) return false;
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const size_t head = sizeof kMagic + key.size();
    if (bytes.size() < head || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0 ||
        bytes.compare(sizeof kMagic, key.size(), key) != 0)
        return false;
    Status st;
    if (!decode_brep_result(bytes.substr(head), where, st, mesh, info) || !st.ok) {
        mesh = {};
        info = {};
        return false;
    }
    return true;
}

void store_cached_brep(const std::string& dir, const std::string& key, const TriangleMesh& mesh, const BrepInfo& info) {
    if (dir.empty()) return;
    std::string bytes(kMagic, sizeof kMagic);
    bytes += key;
    bytes += encode_brep_result(Status::success(), mesh, info);
    store_cache_file(dir, key + ".brepmesh", bytes);
}

}  // namespace csgray::freecad
