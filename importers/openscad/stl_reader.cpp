#include "core/read_file.h"
#include "importers/openscad/stl_reader.h"

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace csgray::openscad {

namespace {

struct Welder {
    TriangleMesh& mesh;
    // Keyed by the exact bit patterns: OpenSCAD prints shared corners identically.
    std::map<std::array<double, 3>, uint32_t> index;

    uint32_t vertex(const Vec3& v) {
        auto [it, fresh] = index.emplace(std::array<double, 3>{v.x, v.y, v.z}, uint32_t(mesh.vertices.size()));
        if (fresh) mesh.vertices.push_back(v);
        return it->second;
    }
    void triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
        uint32_t i = vertex(a), j = vertex(b), k = vertex(c);
        if (i == j || j == k || i == k) return;
        mesh.triangles.push_back({i, j, k});
    }
};

void orient_outward(TriangleMesh& m) {
    double six_volume = 0;
    for (const auto& t : m.triangles)
        six_volume += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
    if (six_volume < 0)
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

bool looks_binary(std::string_view d) {
    if (d.size() < 84) return false;
    uint32_t n;
    std::memcpy(&n, d.data() + 80, 4);
    // "solid" also starts some binary headers, so the size decides when it matches exactly.
    if (84 + uint64_t(n) * 50 == d.size()) return true;
    return d.substr(0, 5) != "solid";
}

Status parse_binary(std::string_view d, const std::string& name, const Limits& limits, TriangleMesh& out) {
    uint32_t n;
    std::memcpy(&n, d.data() + 80, 4);
    if (84 + uint64_t(n) * 50 > d.size())
        return Status::error({name}, "binary STL declares " + std::to_string(n) + " triangles but is only " +
                                         std::to_string(d.size()) + " bytes");
    if (Status lim = check_mesh_triangles(limits, n, {name}); !lim.ok) return lim;
    Welder w{out, {}};
    for (uint32_t t = 0; t < n; ++t) {
        const char* p = d.data() + 84 + size_t(t) * 50 + 12;  // skip the normal
        Vec3 c[3];
        for (int k = 0; k < 3; ++k) {
            float f[3];
            std::memcpy(f, p + 12 * k, 12);
            c[k] = Vec3{f[0], f[1], f[2]};
        }
        w.triangle(c[0], c[1], c[2]);
    }
    return Status::success();
}

Status parse_ascii(std::string_view d, const std::string& name, const Limits& limits, TriangleMesh& out) {
    Welder w{out, {}};
    Vec3 corners[3];
    int count = 0;
    uint64_t facets = 0;
    int line = 1;
    size_t pos = 0;
    while (pos < d.size()) {
        size_t nl = d.find('\n', pos);
        std::string_view l = d.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? d.size() : nl + 1;
        size_t b = l.find_first_not_of(" \t\r");
        if (b != std::string_view::npos) {
            l.remove_prefix(b);
            if (l.substr(0, 6) == "vertex") {
                if (count == 3) return Status::error({name, line, 0, {}}, "a facet with more than three vertices");
                std::string s(l.substr(6));
                std::istringstream in(s);
                in.imbue(std::locale::classic());
                double x, y, z;
                if (!(in >> x >> y >> z)) return Status::error({name, line, 0, {}}, "malformed vertex line");
                corners[count++] = Vec3{x, y, z};
            } else if (l.substr(0, 8) == "endfacet") {
                if (count != 3) return Status::error({name, line, 0, {}}, "a facet without three vertices");
                if (++facets > limits.mesh_triangles) return check_mesh_triangles(limits, facets, {name, line, 0, {}});
                w.triangle(corners[0], corners[1], corners[2]);
                count = 0;
            }
        }
        ++line;
    }
    return Status::success();
}

}  // namespace

Status parse_stl(std::string_view data, const std::string& display_name, TriangleMesh& out,
                 const StlReadOptions& options) {
    out = TriangleMesh{};
    if (Status lim = check_file_bytes(options.limits, data.size(), {display_name}); !lim.ok) return lim;
    Status st = looks_binary(data) ? parse_binary(data, display_name, options.limits, out)
                                   : parse_ascii(data, display_name, options.limits, out);
    if (!st.ok) return st;
    orient_outward(out);
    return Status::success();
}

Status read_stl_file(const std::string& path, TriangleMesh& out, const StlReadOptions& options) {
    std::string data;
    if (Status st = read_file_within(options.limits, path, data); !st.ok) return st;
    return parse_stl(data, path, out, options);
}

}  // namespace csgray::openscad
