#include "exporters/openscad/csg_writer.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/convex_faces.h"
#include "exporters/number_text.h"
#include "exporters/tree_walk.h"

namespace csgray::exporters {

namespace {

constexpr uint32_t kMaxIndent = 32;

void indent(std::string& out, uint32_t depth) { out.append(std::min(depth, kMaxIndent), '\t'); }

void append_vec3(std::string& out, const Vec3& v) {
    out += '[', append_number(out, v.x), out += ", ", append_number(out, v.y), out += ", ", append_number(out, v.z), out += ']';
}

// OpenSCAD lists polyhedron faces clockwise seen from outside: [f0, f(n-1), ..., f1], keeping
// the first corner, which is how csgray's reader turns it back into [f0, f1, ...]. Points are
// renumbered in order of first use, the order the reader keeps them in. Both make writing what
// was read give the same text again.
void append_polyhedron(std::string& out, const std::vector<Vec3>& points, const std::vector<std::vector<uint32_t>>& ccw_faces) {
    std::vector<std::vector<uint32_t>> cw_faces;
    cw_faces.reserve(ccw_faces.size());
    for (const auto& face : ccw_faces) {
        std::vector<uint32_t> cw{face[0]};
        cw.insert(cw.end(), face.rbegin(), face.rend() - 1);
        cw_faces.push_back(std::move(cw));
    }
    std::vector<uint32_t> number(points.size(), kNoIndex);
    std::vector<uint32_t> order;
    for (const auto& face : cw_faces)
        for (uint32_t v : face)
            if (number[v] == kNoIndex) number[v] = uint32_t(order.size()), order.push_back(v);
    out += "polyhedron(points = [";
    for (size_t i = 0; i < order.size(); ++i) {
        if (i) out += ", ";
        append_vec3(out, points[order[i]]);
    }
    out += "], faces = [";
    for (size_t f = 0; f < cw_faces.size(); ++f) {
        out += f ? ", [" : "[";
        for (size_t k = 0; k < cw_faces[f].size(); ++k) {
            if (k) out += ", ";
            out += std::to_string(number[cw_faces[f][k]]);
        }
        out += ']';
    }
    out += "], convexity = 1);";
}

void append_fragments(std::string& out, int fragments) {
    out += "$fn = ", out += std::to_string(std::max(fragments, 0)), out += ", $fa = 12, $fs = 2, ";
}

void append_primitive(std::string& out, const Tree& tree, const Primitive& p, const CsgWriteOptions& options) {
    if (p.has_color) {
        out += "color([";
        const float c[4] = {p.color.r, p.color.g, p.color.b, p.color.a};
        for (int k = 0; k < 4; ++k) {
            if (k) out += ", ";
            append_number(out, double(c[k]));  // widened exactly; the reader narrows it back exactly
        }
        out += "]) ";
    }
    out += "multmatrix([";
    for (const auto& row : p.transform.m) {
        out += '[';
        for (int k = 0; k < 4; ++k) {
            if (k) out += ", ";
            append_number(out, row[k]);
        }
        out += "], ";
    }
    out += "[0, 0, 0, 1]]) ";
    switch (p.kind) {
        case PrimitiveKind::Box: out += "cube(size = [1, 1, 1], center = false);"; break;
        case PrimitiveKind::Sphere: out += "sphere(", append_fragments(out, options.fragments), out += "r = 1);"; break;
        case PrimitiveKind::Cone:
            out += "cylinder(", append_fragments(out, options.fragments), out += "h = 1, r1 = ";
            append_number(out, p.cone_r0), out += ", r2 = ", append_number(out, p.cone_r1), out += ", center = false);";
            break;
        case PrimitiveKind::ConvexPolyhedron: {
            const PolygonSoup soup = convex_faces(tree.polyhedra[p.shape]);
            append_polyhedron(out, soup.points, soup.faces);
            break;
        }
        case PrimitiveKind::Torus:
            // OpenSCAD has no torus: the same solid is a circle of radius `minor` around (1, 0)
            // in the xz half-plane swept about z, written as OpenSCAD itself exports it.
            out += "rotate_extrude(angle = 360, convexity = 2, ", append_fragments(out, options.fragments);
            out.resize(out.size() - 2);
            out += ") multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) circle(";
            append_fragments(out, options.fragments), out += "r = ", append_number(out, p.torus_minor), out += ");";
            break;
        case PrimitiveKind::Mesh: {
            const TriangleMesh& m = tree.meshes[p.shape];
            std::vector<std::vector<uint32_t>> faces;
            faces.reserve(m.triangles.size());
            for (const auto& t : m.triangles) faces.push_back({t[0], t[1], t[2]});
            append_polyhedron(out, m.vertices, faces);
            break;
        }
    }
}

// One line only: a newline in the name would end the comment and leak text into the model.
void append_name_comment(std::string& out, const std::string& name) {
    out += " // ";
    for (char c : name) out += (c == '\n' || c == '\r') ? ' ' : c;
}

}  // namespace

Status write_csg_text(const Tree& tree, std::string& out, const CsgWriteOptions& options) {
    out.clear();
    if (!options.header_comment.empty()) {
        size_t start = 0;
        while (start <= options.header_comment.size()) {
            size_t end = options.header_comment.find('\n', start);
            if (end == std::string::npos) end = options.header_comment.size();
            out += "// ", out.append(options.header_comment, start, end - start), out += '\n';
            start = end + 1;
        }
    }
    if (tree.empty()) {
        out += "group();\n";  // what OpenSCAD exports for an empty model
        return Status::success();
    }
    out.reserve(out.size() + tree.primitives.size() * 200 + tree.nodes.size() * 8);
    for (const Primitive& p : tree.primitives)
        if ((p.kind == PrimitiveKind::ConvexPolyhedron && p.shape >= tree.polyhedra.size()) ||
            (p.kind == PrimitiveKind::Mesh && p.shape >= tree.meshes.size()))
            return Status::error({}, "a primitive refers to a missing shape");
    return walk_tree(
        tree,
        [&](uint32_t node, uint32_t depth) {
            const TreeNode& n = tree.nodes[node];
            indent(out, depth);
            if (n.kind == NodeKind::Leaf) {
                const Primitive& p = tree.primitives[n.primitive];
                append_primitive(out, tree, p, options);
                // A FreeCAD object's name (or any named provenance) survives as a comment.
                if (!p.where.object.empty()) append_name_comment(out, p.where.object);
            } else {
                out += to_string(n.kind), out += "() {";
            }
            out += '\n';
        },
        [&](uint32_t, uint32_t depth) {
            indent(out, depth);
            out += "}\n";
        });
}

Status write_csg_file(const std::string& path, const Tree& tree, const CsgWriteOptions& options) {
    std::string text;
    if (Status st = write_csg_text(tree, text, options); !st.ok) return Status::error({path}, "cannot write: " + st.message);
    return write_file_atomically(path, text);
}

}  // namespace csgray::exporters
