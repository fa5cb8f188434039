#include <charconv>
#include <string>

#include "core/atomic_file.h"
#include "importers/native/scene_json.h"
#include "importers/native/tree_check.h"

namespace csgray::native {

namespace {

// Shortest text that reads back as the same double. A '.0' is added to integral values: a bare
// "-0" would be read as the integer 0 and lose its sign.
void put_double(std::string& out, double x) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    std::string_view s(buf, size_t(end - buf));
    out += s;
    if (s.find_first_of(".eE") == std::string_view::npos) out += ".0";
}

void put_uint(std::string& out, uint64_t x) {
    char buf[24];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    out.append(buf, end);
}

// Length of the valid UTF-8 sequence at s[i], or 0.
size_t utf8_length(std::string_view s, size_t i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return 0;
    return n;
}

// JSON strings must be UTF-8: a byte that is not becomes U+FFFD (the one lossy case).
void put_string(std::string& out, std::string_view s) {
    out += '"';
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == '"' || c == '\\') {
            out += '\\', out += char(c), ++i;
        } else if (c < 0x20) {
            static const char* hex = "0123456789abcdef";
            out += "\\u00", out += hex[c >> 4], out += hex[c & 15], ++i;
        } else if (size_t n = utf8_length(s, i)) {
            out.append(s.substr(i, n)), i += n;
        } else {
            out += "\\ufffd", ++i;
        }
    }
    out += '"';
}

void put_vec3(std::string& out, const Vec3& v) {
    out += '[', put_double(out, v.x), out += ", ", put_double(out, v.y), out += ", ", put_double(out, v.z), out += ']';
}

const char* kind_name(PrimitiveKind k) {
    switch (k) {
        case PrimitiveKind::Box: return "box";
        case PrimitiveKind::Sphere: return "sphere";
        case PrimitiveKind::Cone: return "cone";
        case PrimitiveKind::ConvexPolyhedron: return "polyhedron";
        case PrimitiveKind::Mesh: return "mesh";
        case PrimitiveKind::Torus: return "torus";
    }
    return "?";
}

bool is_default(const Color& c) {
    const Color d;
    return c.r == d.r && c.g == d.g && c.b == d.b && c.a == d.a;
}

void put_primitive(std::string& out, const Primitive& p) {
    out += "{\"kind\": \"", out += kind_name(p.kind), out += "\", \"transform\": [";
    for (int r = 0; r < 3; ++r) {
        out += r ? ", [" : "[";
        for (int k = 0; k < 4; ++k) {
            if (k) out += ", ";
            put_double(out, p.transform.m[r][k]);
        }
        out += ']';
    }
    out += ']';
    // Fields equal to the reader's defaults are left out; everything else is written exactly.
    if (p.kind == PrimitiveKind::Cone || p.cone_r0 != 1 || p.cone_r1 != 1) {
        out += ", \"r0\": ", put_double(out, p.cone_r0);
        out += ", \"r1\": ", put_double(out, p.cone_r1);
    }
    if (p.kind == PrimitiveKind::Torus || p.torus_minor != Primitive{}.torus_minor)
        out += ", \"minor\": ", put_double(out, p.torus_minor);
    if (p.shape != kNoIndex) out += ", \"shape\": ", put_uint(out, p.shape);
    if (p.has_color || !is_default(p.color)) {
        out += ", \"color\": [";
        const float c[4] = {p.color.r, p.color.g, p.color.b, p.color.a};
        for (int k = 0; k < 4; ++k) {
            if (k) out += ", ";
            put_double(out, double(c[k]));  // a float widened exactly; read back and narrowed exactly
        }
        out += ']';
        if (!p.has_color) out += ", \"has_color\": false";
    }
    out += ", \"input_index\": ", put_uint(out, p.input_index);
    const SourceLocation& w = p.where;
    if (!w.file.empty() || w.line || w.column || !w.object.empty()) {
        out += ", \"where\": {";
        const char* sep = "";
        if (!w.file.empty()) out += "\"file\": ", put_string(out, w.file), sep = ", ";
        if (w.line) out += sep, out += "\"line\": ", put_uint(out, uint64_t(w.line)), sep = ", ";
        if (w.column) out += sep, out += "\"column\": ", put_uint(out, uint64_t(w.column)), sep = ", ";
        if (!w.object.empty()) out += sep, out += "\"object\": ", put_string(out, w.object);
        out += '}';
    }
    out += '}';
}

}  // namespace

Status encode_json(const Tree& tree, const std::string& display_name, std::string& out) {
    if (auto issue = check_tree(tree)) return Status::error({display_name}, "cannot write this tree: " + issue->message);
    out.clear();
    out.reserve(256 + tree.nodes.size() * 24 + tree.primitives.size() * 240);
    out += "{\n  \"format\": \"csgray-scene\",\n  \"version\": 1,\n  \"root\": ";
    if (tree.root == kNoIndex) out += "null";
    else put_uint(out, tree.root);
    out += ",\n  \"nodes\": [";
    for (size_t i = 0; i < tree.nodes.size(); ++i) {
        const TreeNode& n = tree.nodes[i];
        out += i ? ",\n    {\"" : "\n    {\"";
        out += n.kind == NodeKind::Leaf ? "leaf" : to_string(n.kind);
        out += "\": ";
        if (n.kind == NodeKind::Leaf) {
            put_uint(out, n.primitive);
        } else {
            out += '[';
            for (size_t k = 0; k < n.children.size(); ++k) {
                if (k) out += ", ";
                put_uint(out, n.children[k]);
            }
            out += ']';
        }
        out += '}';
    }
    out += tree.nodes.empty() ? "],\n  \"primitives\": [" : "\n  ],\n  \"primitives\": [";
    for (size_t i = 0; i < tree.primitives.size(); ++i) {
        out += i ? ",\n    " : "\n    ";
        put_primitive(out, tree.primitives[i]);
    }
    out += tree.primitives.empty() ? "]" : "\n  ]";
    if (!tree.polyhedra.empty()) {
        out += ",\n  \"polyhedra\": [";
        for (size_t i = 0; i < tree.polyhedra.size(); ++i) {
            const ConvexPolyhedron& poly = tree.polyhedra[i];
            out += i ? ",\n    {\"planes\": [" : "\n    {\"planes\": [";
            for (size_t k = 0; k < poly.planes.size(); ++k) {
                const Plane& pl = poly.planes[k];
                out += k ? ", [" : "[";
                put_double(out, pl.normal.x), out += ", ", put_double(out, pl.normal.y), out += ", ";
                put_double(out, pl.normal.z), out += ", ", put_double(out, pl.offset), out += ']';
            }
            out += "],\n     \"vertices\": [";
            for (size_t k = 0; k < poly.vertices.size(); ++k) {
                if (k) out += ", ";
                put_vec3(out, poly.vertices[k]);
            }
            out += "]}";
        }
        out += "\n  ]";
    }
    if (!tree.meshes.empty()) {
        out += ",\n  \"meshes\": [";
        for (size_t i = 0; i < tree.meshes.size(); ++i) {
            const TriangleMesh& mesh = tree.meshes[i];
            out += i ? ",\n    {\"vertices\": [" : "\n    {\"vertices\": [";
            for (size_t k = 0; k < mesh.vertices.size(); ++k) {
                if (k) out += ", ";
                put_vec3(out, mesh.vertices[k]);
            }
            out += "],\n     \"triangles\": [";
            for (size_t k = 0; k < mesh.triangles.size(); ++k) {
                const auto& t = mesh.triangles[k];
                out += k ? ", [" : "[";
                put_uint(out, t[0]), out += ", ", put_uint(out, t[1]), out += ", ", put_uint(out, t[2]), out += ']';
            }
            out += ']';
            // Optional, so files without per-triangle colours read as before.
            if (!mesh.triangle_colors.empty()) {
                out += ",\n     \"triangle_colors\": [";
                for (size_t k = 0; k < mesh.triangle_colors.size(); ++k) {
                    const Color& c = mesh.triangle_colors[k];
                    const float rgba[4] = {c.r, c.g, c.b, c.a};
                    out += k ? ", [" : "[";
                    for (int j = 0; j < 4; ++j) {
                        if (j) out += ", ";
                        put_double(out, double(rgba[j]));  // exact, as primitive colours
                    }
                    out += ']';
                }
                out += ']';
            }
            out += '}';
        }
        out += "\n  ]";
    }
    out += "\n}\n";
    return Status::success();
}

Status write_json_file(const std::string& path, const Tree& tree) {
    std::string text;
    if (Status st = encode_json(tree, path, text); !st.ok) return st;
    return write_file_atomically(path, text);
}

}  // namespace csgray::native
