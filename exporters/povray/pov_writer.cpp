#include "exporters/povray/pov_writer.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/color_scheme.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "exporters/number_text.h"
#include "exporters/tree_walk.h"

namespace csgray::exporters {

namespace {

constexpr uint32_t kMaxIndent = 32;

// csgray (x, y, z) -> POV-Ray (x, z, y).
Vec3 to_pov(Vec3 v) { return {v.x, v.z, v.y}; }

void append_vector(std::string& out, Vec3 v) {
    out += '<', append_number(out, v.x), out += ", ", append_number(out, v.y), out += ", ", append_number(out, v.z), out += '>';
}

// POV-Ray's matrix is row-vector: p' = [x y z 1] * M (4x3), so its 3x3 part is the transpose of
// csgray's column-vector A, and its last row is the translation; both after the axis swap.
void append_matrix(std::string& out, const Affine& a) {
    const int row[3] = {0, 2, 1};  // P * A: csgray rows x, z, y become POV rows x, y, z
    out += "matrix <";
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) append_number(out, a.m[row[j]][i]), out += ", ";
    for (int j = 0; j < 3; ++j) {
        append_number(out, a.m[row[j]][3]);
        if (j < 2) out += ", ";
    }
    out += '>';
}

// Cornfield's preview colours (core/color_scheme.h): POV-Ray gives a difference's cut surface the
// texture of the object that cut it, so an uncoloured cutter in the cut colour draws it as
// csgray does.
void append_modifiers(std::string& out, const Primitive& p, bool cut) {
    const Rgb8 rgb = cut ? cornfield_scheme().cut : cornfield_scheme().base;
    const Color c = p.has_color ? p.color : Color{rgb.r / 255.f, rgb.g / 255.f, rgb.b / 255.f, 1.f};
    out += " pigment { color rgb <";
    append_number(out, c.r), out += ", ", append_number(out, c.g), out += ", ", append_number(out, c.b);
    out += "> } ";
    append_matrix(out, p.transform);
}

// Shapes shared by several primitives are declared once and instanced with object { }.
void append_declarations(std::string& out, const Tree& tree) {
    for (size_t i = 0; i < tree.polyhedra.size(); ++i) {
        out += "#declare csgray_polyhedron_" + std::to_string(i) + " = intersection {\n";
        for (const Plane& pl : tree.polyhedra[i].planes) {
            out += "  plane { ", append_vector(out, pl.normal), out += ", ", append_number(out, pl.offset), out += " }\n";
        }
        out += "}\n";
    }
    for (size_t i = 0; i < tree.meshes.size(); ++i) {
        const TriangleMesh& m = tree.meshes[i];
        out += "#declare csgray_mesh_" + std::to_string(i) + " = mesh2 {\n  vertex_vectors { " + std::to_string(m.vertices.size());
        for (const Vec3& v : m.vertices) out += ", ", append_vector(out, v);
        out += " }\n  face_indices { " + std::to_string(m.triangles.size());
        for (const auto& t : m.triangles)
            out += ", <" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + ">";
        // A mesh takes part in CSG only with an inside_vector (POV-Ray's parity test).
        out += " }\n  inside_vector <0, 0, 1>\n}\n";
    }
}

void append_primitive(std::string& out, const Primitive& p, bool cut) {
    switch (p.kind) {
        case PrimitiveKind::Box: out += "box { <0, 0, 0>, <1, 1, 1>"; break;
        case PrimitiveKind::Sphere: out += "sphere { <0, 0, 0>, 1"; break;
        case PrimitiveKind::Cone:
            out += "cone { <0, 0, 0>, ", append_number(out, p.cone_r0), out += ", <0, 0, 1>, ", append_number(out, p.cone_r1);
            break;
        case PrimitiveKind::ConvexPolyhedron: out += "object { csgray_polyhedron_" + std::to_string(p.shape); break;
        case PrimitiveKind::Mesh: out += "object { csgray_mesh_" + std::to_string(p.shape); break;
        case PrimitiveKind::Torus:
            // POV-Ray's torus circles its local y axis, csgray's the local z axis: turned before
            // the placement. sturm: POV-Ray's more careful quartic solver, for thin and horn tori.
            out += "torus { 1, ", append_number(out, p.torus_minor), out += " sturm rotate <90, 0, 0>";
            break;
    }
    append_modifiers(out, p, cut);
    out += " }";
}

void append_preamble(std::string& out, const PovOptions& o) {
    const Camera& cam = o.camera;
    const double aspect = double(o.width) / double(o.height);
    // POV-Ray's `angle` is the horizontal field of view; csgray's fov is vertical.
    const double hfov = 2 * std::atan(std::tan(cam.fov_degrees * kPi / 360) * aspect) * 180 / kPi;
    out += "// POV-Ray 3.7 scene written by csgray";
    if (!o.source_name.empty()) out += " from " + o.source_name;
    out += ".\n// Render: povray +W" + std::to_string(o.width) + " +H" + std::to_string(o.height) +
           " File_Gamma=1.0 -A scene.pov  (csgray's shading, written linearly)\n";
    out += "// Axes: csgray (x, y, z), right-handed, z up  ->  POV-Ray (x, z, y), left-handed, y up.\n";
    out += "#version 3.7;\n";
    out += "global_settings { assumed_gamma 1.0 ambient_light rgb <1, 1, 1> }\n";
    out += "background { color rgb <1, 1, ", append_number(out, 229.0 / 255.0), out += "> }\n";
    // OpenSCAD's preview lighting, as csgray renders it (core/render_frame.h): 0.2 ambient and two
    // opposite parallel lights fixed to the camera, c * (0.2 + |n.l|).
    out += "#default { finish { ambient 0.2 diffuse 1 specular 0 phong 0 } }\n";
    out += "camera {\n  perspective\n  location ", append_vector(out, to_pov(cam.eye));
    out += "\n  sky ", append_vector(out, to_pov(cam.up));
    out += "\n  up y\n  right x * ", append_number(out, aspect);
    out += "\n  angle ", append_number(out, hfov);
    out += "\n  look_at ", append_vector(out, to_pov(cam.target));
    out += "\n}\n";
    const Vec3 l = preview_light(cam);
    const double far = 100 * length(cam.eye - cam.target) + 1;
    for (double side : {1.0, -1.0}) {
        out += "light_source { ", append_vector(out, to_pov(cam.target + l * (side * far)));
        out += " color rgb <1, 1, 1> parallel point_at ", append_vector(out, to_pov(cam.target)), out += " shadowless }\n";
    }
}

}  // namespace

Status write_pov_text(const Tree& tree, const PovOptions& options, std::string& out) {
    out.clear();
    if (options.width <= 0 || options.height <= 0) return Status::error({}, "image size must be positive");
    if (Status st = options.camera.validate(); !st.ok) return st;
    for (const Primitive& p : tree.primitives)
        if ((p.kind == PrimitiveKind::ConvexPolyhedron && p.shape >= tree.polyhedra.size()) ||
            (p.kind == PrimitiveKind::Mesh && p.shape >= tree.meshes.size()))
            return Status::error({}, "a primitive refers to a missing shape");
    append_preamble(out, options);
    append_declarations(out, tree);
    out.reserve(out.size() + tree.primitives.size() * 260);
    const std::vector<uint8_t> cut = cut_primitives(tree);
    return walk_tree(
        tree,
        [&](uint32_t node, uint32_t depth) {
            const TreeNode& n = tree.nodes[node];
            out.append(std::min(depth, kMaxIndent), ' ');
            if (n.kind == NodeKind::Leaf) append_primitive(out, tree.primitives[n.primitive], cut[n.primitive]);
            else out += to_string(n.kind), out += " {";
            out += '\n';
        },
        [&](uint32_t, uint32_t depth) {
            out.append(std::min(depth, kMaxIndent), ' ');
            out += "}\n";
        });
}

Status write_pov_file(const std::string& path, const Tree& tree, const PovOptions& options) {
    std::string text;
    if (Status st = write_pov_text(tree, options, text); !st.ok) return Status::error({path}, "cannot write: " + st.message);
    return write_file_atomically(path, text);
}

}  // namespace csgray::exporters
