#include <nlohmann/json.hpp>

#include <cmath>

#include "core/limits.h"
#include "importers/native/file_bytes.h"
#include "importers/native/json_position.h"
#include "importers/native/scene_json.h"
#include "importers/native/tree_check.h"

namespace csgray::native {

namespace {

using json = nlohmann::json;
using Path = std::vector<std::string>;

constexpr int kMaxNesting = 32;  // the schema nests 5 deep; more is not a scene

Path operator/(const Path& p, const std::string& key) {
    Path r = p;
    r.push_back(key);
    return r;
}
Path operator/(const Path& p, size_t index) { return p / std::to_string(index); }

std::string pointer(const Path& p) {
    std::string s;
    for (const std::string& k : p) s += "/" + k;
    return s.empty() ? "/" : s;
}

// A schema violation: carried out of the decoder as an exception-free value.
struct Problem {
    Path path;
    std::string message;
};

class Decoder {
public:
    explicit Decoder(std::optional<Problem>& problem) : problem_(problem) {}

    bool run(const json& doc, Tree& out);

private:
    std::optional<Problem>& problem_;

    bool fail(const Path& p, std::string message) {
        if (!problem_) problem_ = Problem{p, std::move(message)};
        return false;
    }
    const json* member(const json& obj, const Path& p, const char* key, bool required) {
        auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) fail(p, std::string("missing \"") + key + "\"");
            return nullptr;
        }
        return &*it;
    }
    bool only_keys(const json& obj, const Path& p, std::initializer_list<const char*> keys) {
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            bool known = false;
            for (const char* k : keys) known = known || it.key() == k;
            if (!known) return fail(p / it.key(), "unknown key \"" + it.key() + "\"");
        }
        return true;
    }
    bool index(const json& v, const Path& p, uint32_t& out) {
        if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<int64_t>() < 0))
            return fail(p, "expected a non-negative integer");
        uint64_t x = v.get<uint64_t>();
        if (x >= 0xffffffffu) return fail(p, "index " + std::to_string(x) + " is too large");
        out = uint32_t(x);
        return true;
    }
    bool integer(const json& v, const Path& p, int& out) {
        if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() > 0x7fffffff)
            return fail(p, "expected a non-negative integer");
        out = int(v.get<int64_t>());
        return true;
    }
    bool number(const json& v, const Path& p, double& out) {
        if (!v.is_number()) return fail(p, "expected a number");
        out = v.get<double>();
        if (!std::isfinite(out)) return fail(p, "number is not finite");
        return true;
    }
    bool numbers(const json& v, const Path& p, size_t n, double* out) {
        if (!v.is_array() || v.size() != n) return fail(p, "expected an array of " + std::to_string(n) + " numbers");
        for (size_t i = 0; i < n; ++i)
            if (!number(v[i], p / i, out[i])) return false;
        return true;
    }
    bool vec3(const json& v, const Path& p, Vec3& out) {
        double x[3];
        if (!numbers(v, p, 3, x)) return false;
        out = {x[0], x[1], x[2]};
        return true;
    }
    bool array(const json* v, const Path& p) { return v->is_array() || fail(p, "expected an array"); }
    bool string(const json& v, const Path& p, std::string& out) {
        if (!v.is_string()) return fail(p, "expected a string");
        out = v.get<std::string>();
        return true;
    }

    bool node(const json& v, const Path& p, TreeNode& out);
    bool primitive(const json& v, const Path& p, uint32_t position, Primitive& out);
    bool polyhedron(const json& v, const Path& p, ConvexPolyhedron& out);
    bool mesh(const json& v, const Path& p, TriangleMesh& out);
};

bool Decoder::node(const json& v, const Path& p, TreeNode& out) {
    if (!v.is_object() || v.size() != 1)
        return fail(p, "a node is {\"leaf\": primitive} or {\"union\" | \"intersection\" | \"difference\": [children]}");
    const std::string& key = v.begin().key();
    const json& value = v.begin().value();
    if (key == "leaf") {
        out.kind = NodeKind::Leaf;
        return index(value, p / key, out.primitive);
    }
    if (key == "union") out.kind = NodeKind::Union;
    else if (key == "intersection") out.kind = NodeKind::Intersection;
    else if (key == "difference") out.kind = NodeKind::Difference;
    else return fail(p / key, "unknown node kind \"" + key + "\" (leaf, union, intersection, difference)");
    if (!value.is_array()) return fail(p / key, "expected an array of child node indices");
    out.children.resize(value.size());
    for (size_t k = 0; k < value.size(); ++k)
        if (!index(value[k], p / key / k, out.children[k])) return false;
    return true;
}

bool Decoder::primitive(const json& v, const Path& p, uint32_t position, Primitive& out) {
    if (!v.is_object()) return fail(p, "a primitive is an object");
    if (!only_keys(v, p, {"kind", "transform", "r0", "r1", "minor", "shape", "color", "has_color", "input_index", "where"})) return false;
    const json* kind = member(v, p, "kind", true);
    if (!kind) return false;
    std::string k;
    if (!string(*kind, p / "kind", k)) return false;
    if (k == "box") out.kind = PrimitiveKind::Box;
    else if (k == "sphere") out.kind = PrimitiveKind::Sphere;
    else if (k == "cone") out.kind = PrimitiveKind::Cone;
    else if (k == "polyhedron") out.kind = PrimitiveKind::ConvexPolyhedron;
    else if (k == "mesh") out.kind = PrimitiveKind::Mesh;
    else if (k == "torus") out.kind = PrimitiveKind::Torus;
    else return fail(p / "kind", "unknown primitive kind \"" + k + "\" (box, sphere, cone, polyhedron, mesh, torus)");

    if (const json* t = member(v, p, "transform", false)) {
        const Path tp = p / "transform";
        if (!t->is_array() || (t->size() != 3 && t->size() != 4)) return fail(tp, "expected 3 (or 4) rows of 4 numbers");
        for (size_t r = 0; r < 3; ++r)
            if (!numbers((*t)[r], tp / r, 4, out.transform.m[r].data())) return false;
        if (t->size() == 4) {
            double last[4];
            if (!numbers((*t)[3], tp / 3, 4, last)) return false;
            if (last[0] != 0 || last[1] != 0 || last[2] != 0 || last[3] != 1) return fail(tp / 3, "the fourth row must be [0, 0, 0, 1]");
        }
    }
    if (const json* r0 = member(v, p, "r0", false); r0 && !number(*r0, p / "r0", out.cone_r0)) return false;
    if (const json* r1 = member(v, p, "r1", false); r1 && !number(*r1, p / "r1", out.cone_r1)) return false;
    if (const json* m = member(v, p, "minor", false); m && !number(*m, p / "minor", out.torus_minor)) return false;
    if (const json* s = member(v, p, "shape", false); s && !index(*s, p / "shape", out.shape)) return false;
    const json* color = member(v, p, "color", false);
    if (color) {
        double c[4] = {0, 0, 0, 1};
        if (!color->is_array() || (color->size() != 3 && color->size() != 4)) return fail(p / "color", "expected [r, g, b] or [r, g, b, a]");
        for (size_t i = 0; i < color->size(); ++i)
            if (!number((*color)[i], p / "color" / i, c[i])) return false;
        out.color = {float(c[0]), float(c[1]), float(c[2]), float(c[3])};
    }
    out.has_color = color != nullptr;
    if (const json* h = member(v, p, "has_color", false)) {
        if (!h->is_boolean()) return fail(p / "has_color", "expected true or false");
        out.has_color = h->get<bool>();
    }
    out.input_index = position;
    if (const json* i = member(v, p, "input_index", false); i && !index(*i, p / "input_index", out.input_index)) return false;
    if (const json* w = member(v, p, "where", false)) {
        const Path wp = p / "where";
        if (!w->is_object()) return fail(wp, "expected {\"file\", \"line\", \"column\", \"object\"}");
        if (!only_keys(*w, wp, {"file", "line", "column", "object"})) return false;
        if (const json* f = member(*w, wp, "file", false); f && !string(*f, wp / "file", out.where.file)) return false;
        if (const json* l = member(*w, wp, "line", false); l && !integer(*l, wp / "line", out.where.line)) return false;
        if (const json* c = member(*w, wp, "column", false); c && !integer(*c, wp / "column", out.where.column)) return false;
        if (const json* o = member(*w, wp, "object", false); o && !string(*o, wp / "object", out.where.object)) return false;
    }
    return true;
}

bool Decoder::polyhedron(const json& v, const Path& p, ConvexPolyhedron& out) {
    if (!v.is_object()) return fail(p, "a polyhedron is {\"planes\": [[nx, ny, nz, d], ...], \"vertices\": [[x, y, z], ...]}");
    if (!only_keys(v, p, {"planes", "vertices"})) return false;
    const json* planes = member(v, p, "planes", true);
    const json* vertices = member(v, p, "vertices", true);
    if (!planes || !vertices || !array(planes, p / "planes") || !array(vertices, p / "vertices")) return false;
    out.planes.resize(planes->size());
    for (size_t i = 0; i < planes->size(); ++i) {
        double x[4];
        if (!numbers((*planes)[i], p / "planes" / i, 4, x)) return false;
        out.planes[i] = {{x[0], x[1], x[2]}, x[3]};
    }
    out.vertices.resize(vertices->size());
    for (size_t i = 0; i < vertices->size(); ++i)
        if (!vec3((*vertices)[i], p / "vertices" / i, out.vertices[i])) return false;
    return true;
}

bool Decoder::mesh(const json& v, const Path& p, TriangleMesh& out) {
    if (!v.is_object()) return fail(p, "a mesh is {\"vertices\": [[x, y, z], ...], \"triangles\": [[a, b, c], ...]}");
    if (!only_keys(v, p, {"vertices", "triangles", "triangle_colors"})) return false;
    const json* vertices = member(v, p, "vertices", true);
    const json* triangles = member(v, p, "triangles", true);
    if (!vertices || !triangles || !array(vertices, p / "vertices") || !array(triangles, p / "triangles")) return false;
    out.vertices.resize(vertices->size());
    for (size_t i = 0; i < vertices->size(); ++i)
        if (!vec3((*vertices)[i], p / "vertices" / i, out.vertices[i])) return false;
    out.triangles.resize(triangles->size());
    for (size_t i = 0; i < triangles->size(); ++i) {
        const json& t = (*triangles)[i];
        if (!t.is_array() || t.size() != 3) return fail(p / "triangles" / i, "expected [a, b, c]");
        for (size_t k = 0; k < 3; ++k)
            if (!index(t[k], p / "triangles" / i / k, out.triangles[i][k])) return false;
    }
    if (const json* colors = member(v, p, "triangle_colors", false)) {
        const Path at = p / "triangle_colors";
        if (!array(colors, at)) return false;
        if (colors->size() != triangles->size())
            return fail(at, "has " + std::to_string(colors->size()) + " colours for " + std::to_string(triangles->size()) +
                                " triangles (one [r, g, b, a] per triangle)");
        out.triangle_colors.resize(colors->size());
        for (size_t i = 0; i < colors->size(); ++i) {
            const json& c = (*colors)[i];
            if (!c.is_array() || c.size() != 4) return fail(at / i, "expected [r, g, b, a]");
            double rgba[4];
            for (size_t k = 0; k < 4; ++k)
                if (!number(c[k], at / i / k, rgba[k])) return false;
            out.triangle_colors[i] = {float(rgba[0]), float(rgba[1]), float(rgba[2]), float(rgba[3])};
        }
    }
    return true;
}

bool Decoder::run(const json& doc, Tree& out) {
    const Path top;
    if (!doc.is_object()) return fail(top, "a csgray scene is a JSON object");
    if (!only_keys(doc, top, {"format", "version", "root", "nodes", "primitives", "polyhedra", "meshes"})) return false;
    const json* format = member(doc, top, "format", true);
    if (!format) return false;
    if (!format->is_string() || format->get<std::string>() != "csgray-scene")
        return fail(top / "format", "expected \"csgray-scene\"");
    const json* version = member(doc, top, "version", true);
    if (!version) return false;
    if (!version->is_number_integer() || version->get<int64_t>() != 1)
        return fail(top / "version", "unsupported version " + version->dump() + "; this csgray reads version 1");
    const json* root = member(doc, top, "root", true);
    if (!root) return false;
    out.root = kNoIndex;
    if (!root->is_null() && !index(*root, top / "root", out.root)) return false;

    const json* nodes = member(doc, top, "nodes", true);
    const json* prims = member(doc, top, "primitives", true);
    if (!nodes || !prims || !array(nodes, top / "nodes") || !array(prims, top / "primitives")) return false;
    out.nodes.resize(nodes->size());
    for (size_t i = 0; i < nodes->size(); ++i)
        if (!node((*nodes)[i], top / "nodes" / i, out.nodes[i])) return false;
    out.primitives.resize(prims->size());
    for (size_t i = 0; i < prims->size(); ++i)
        if (!primitive((*prims)[i], top / "primitives" / i, uint32_t(i), out.primitives[i])) return false;
    if (const json* polys = member(doc, top, "polyhedra", false)) {
        if (!array(polys, top / "polyhedra")) return false;
        out.polyhedra.resize(polys->size());
        for (size_t i = 0; i < polys->size(); ++i)
            if (!polyhedron((*polys)[i], top / "polyhedra" / i, out.polyhedra[i])) return false;
    }
    if (const json* meshes = member(doc, top, "meshes", false)) {
        if (!array(meshes, top / "meshes")) return false;
        out.meshes.resize(meshes->size());
        for (size_t i = 0; i < meshes->size(); ++i)
            if (!mesh((*meshes)[i], top / "meshes" / i, out.meshes[i])) return false;
    }
    return true;
}

// The JSON path of the value a TreeIssue names.
Path issue_path(const Tree& tree, const TreeIssue& issue) {
    const Path top;
    switch (issue.part) {
        case TreePart::Root: return top / "root";
        case TreePart::Node: return top / "nodes" / issue.index;
        case TreePart::Child: {
            const char* key = issue.index < tree.nodes.size() ? to_string(tree.nodes[issue.index].kind) : "union";
            return top / "nodes" / issue.index / key / issue.sub;
        }
        case TreePart::Primitive: return top / "primitives" / issue.index;
        case TreePart::PolyhedronPlane: return top / "polyhedra" / issue.index / "planes" / issue.sub;
        case TreePart::PolyhedronVertex: return top / "polyhedra" / issue.index / "vertices" / issue.sub;
        case TreePart::MeshVertex: return top / "meshes" / issue.index / "vertices" / issue.sub;
        case TreePart::MeshTriangle: return top / "meshes" / issue.index / "triangles" / issue.sub;
    }
    return top;
}

Status located(std::string_view text, const std::string& name, size_t offset, const std::string& message) {
    int line = 0, column = 0;
    line_and_column(text, offset, line, column);
    return Status::error({name, line, column, {}}, message);
}

}  // namespace

Status decode_json(std::string_view text, const std::string& display_name, Tree& out,
                   const JsonReadOptions& options) {
    out = Tree{};
    if (size_t deep = json_too_deep(text, kMaxNesting); deep != std::string_view::npos)
        return located(text, display_name, deep, "nesting deeper than " + std::to_string(kMaxNesting) + " levels is not a csgray scene");
    json doc;
    try {
        doc = json::parse(text.begin(), text.end(), nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        // e.byte is 1-based and points just past the offending character.
        size_t at = e.byte > 0 ? e.byte - 1 : 0;
        std::string what = e.what();
        if (size_t cut = what.find(": syntax error"); cut != std::string::npos) what = what.substr(cut + 2);
        else if (size_t colon = what.rfind("]: "); colon != std::string::npos) what = what.substr(colon + 3);
        return located(text, display_name, std::min(at, text.size()), "invalid JSON: " + what);
    } catch (const json::exception& e) {
        // A number beyond double's range (1e999) is out_of_range, not parse_error, and carries no
        // offset: located at the number it quotes (found by fuzz/json_reader_fuzz; it escaped
        // as an exception before).
        std::string what = e.what();
        size_t at = 0;
        if (size_t q = what.find('\''), q2 = what.rfind('\''); q != std::string::npos && q2 > q)
            if (size_t pos = text.find(what.substr(q + 1, q2 - q - 1)); pos != std::string_view::npos) at = pos;
        if (size_t cut = what.find("] "); cut != std::string::npos) what = what.substr(cut + 2);
        return located(text, display_name, at, "invalid JSON: " + what);
    }
    // The configured node limit, before the tree is built from the document.
    if (auto it = doc.find("nodes"); it != doc.end() && it->is_array())
        if (Status lim = check_nodes(options.limits, it->size(), {display_name}); !lim.ok) return lim;
    std::optional<Problem> problem;
    Decoder decoder(problem);
    if (!decoder.run(doc, out) || problem) {
        out = Tree{};
        return located(text, display_name, json_value_offset(text, problem->path), "at " + pointer(problem->path) + ": " + problem->message);
    }
    if (auto issue = check_tree(out)) {
        Path p = issue_path(out, *issue);
        out = Tree{};
        return located(text, display_name, json_value_offset(text, p), "at " + pointer(p) + ": " + issue->message);
    }
    return Status::success();
}

Status read_json_file(const std::string& path, Tree& out, const JsonReadOptions& options) {
    std::string bytes;
    if (Status st = read_file_bytes(path, options.limits, bytes); !st.ok) return st;
    return decode_json(bytes, path, out, options);
}

}  // namespace csgray::native
