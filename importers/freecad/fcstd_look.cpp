// FreeCAD's look of a shown object, from its view provider in GuiDocument.xml (0.20/0.21,
// PartGui::ViewProviderPartExt): ShapeColor, Transparency (0-100) and DiffuseColor, the colours
// FreeCAD actually draws: one entry colours the whole shape, one per face (in TopExp::MapShapes
// order, brep_mesh.h) colours each face. Colours are App::Color::getPackedValue,
// r << 24 | g << 16 | b << 8 | a, where FreeCAD before 1.0 keeps transparency (0 = opaque) in a.
#include <algorithm>
#include <array>
#include <map>

#include "core/byte_io.h"
#include "importers/freecad/fcstd_reader_state.h"

namespace csgray::freecad::reading {

namespace {

Color unpack(uint32_t packed) {
    Color c;
    c.r = float((packed >> 24) & 0xff) / 255.f;
    c.g = float((packed >> 16) & 0xff) / 255.f;
    c.b = float((packed >> 8) & 0xff) / 255.f;
    c.a = 1.f - float(packed & 0xff) / 255.f;
    return c;
}

bool same(const Color& a, const Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }

}  // namespace

Look Reader::look_of(size_t i) const {
    auto it = looks.find(doc.objects[i].name);
    return it != looks.end() ? it->second : Look{};
}

void Reader::read_look(pugi::xml_node vp) {
    const std::string object = vp.attribute("name").value();
    Look look;
    bool any = false;
    std::string diffuse_file;
    for (pugi::xml_node p : vp.child("Properties").children("Property")) {
        const std::string name = p.attribute("name").value();
        if (name == "ShapeColor") {
            pugi::xml_attribute v = p.child("PropertyColor").attribute("value");
            if (!v) continue;
            const float alpha = look.color.a;  // from Transparency, whichever comes first
            look.color = unpack(v.as_uint());
            look.color.a = alpha;
            any = true;
        } else if (name == "Transparency") {
            pugi::xml_attribute v = p.child("Integer").attribute("value");
            if (!v) continue;
            look.color.a = 1.f - float(std::clamp(v.as_int(), 0, 100)) / 100.f;
            any = true;
        } else if (name == "DiffuseColor") {
            diffuse_file = p.child("ColorList").attribute("file").value();
        }
    }
    // PropertyColorList's data file: a uint32 count, then that many packed colours, little-endian.
    if (!diffuse_file.empty() && archive.has(diffuse_file)) {
        std::string bytes;
        Status st = archive.read(diffuse_file, bytes);
        ByteReader r(bytes);
        uint32_t count = 0;
        if (st.ok && (!r.get(count) || !r.fits(count, 4)))
            st = Status::error({archive.path(), 0, 0, object}, "DiffuseColor data '" + diffuse_file + "' is shorter than its count");
        if (!st.ok) {
            if (warnings) warnings->push_back(Diagnostic::warning(st.where, st.message + "; its face colours ignored"));
        } else {
            std::vector<Color> faces(count);
            for (Color& c : faces) {
                uint32_t packed = 0;
                r.get(packed);
                c = unpack(packed);
            }
            if (count == 1) {
                // One colour for the whole shape: FreeCAD draws it, with the object's Transparency.
                const float alpha = look.color.a;
                look.color = faces[0];
                look.color.a = alpha;
                any = true;
            } else if (count > 1) {
                // All alike is one colour too (FreeCAD writes that after a Transparency change).
                if (std::all_of(faces.begin(), faces.end(), [&](const Color& c) { return same(c, faces[0]); }))
                    look.color = faces[0];
                else
                    look.faces = std::move(faces);
                any = true;
            }
        }
    }
    if (any) looks[object] = std::move(look);
}

Status Reader::face_colored_leaf(size_t i, const Affine& frame, const Look& look, uint32_t& node, bool& done) {
    node = kNoIndex;
    done = false;
    auto cached = face_colored_mesh_of.find(i);
    uint32_t shape = kNoIndex;
    if (cached != face_colored_mesh_of.end()) {
        shape = cached->second;
    } else {
        face_colored_mesh_of[i] = kNoIndex;
        TriangleMesh mesh;
        BrepInfo info;
        bool empty = false;
        Status st = stored_brep(i, true, mesh, info, empty);
        if (!st.ok) return st;
        if (st = check_mesh_triangles(options.limits, mesh.triangles.size(), where(i)); !st.ok) return st;
        if (!info.has_solid || mesh.triangles.empty() || info.triangle_faces.size() != mesh.triangles.size())
            return Status::success();
        if (look.faces.size() != info.faces) {
            // FreeCAD then keeps drawing the shape in its ShapeColor.
            warn(i, "DiffuseColor lists " + std::to_string(look.faces.size()) + " colours for " +
                        std::to_string(info.faces) + " faces; showing its ShapeColor");
            return Status::success();
        }
        warn_if_open(i, info);
        mesh.triangle_colors.resize(mesh.triangles.size());
        for (size_t k = 0; k < mesh.triangles.size(); ++k) mesh.triangle_colors[k] = look.faces[info.triangle_faces[k]];
        shape = uint32_t(tree.meshes.size());
        tree.meshes.push_back(std::move(mesh));
        face_colored_mesh_of[i] = shape;
    }
    if (shape == kNoIndex) return Status::success();
    node = stored_mesh_leaf(i, shape, frame);
    done = true;
    return Status::success();
}

// The colour that stands for a face-coloured object where one colour must do (a .csg's
// color()): the one most faces have, the first of those on a tie.
Color dominant_color(const std::vector<Color>& faces) {
    std::map<std::array<float, 4>, size_t> counts;
    for (const Color& c : faces) ++counts[{c.r, c.g, c.b, c.a}];
    Color best = Look{}.color;
    size_t best_count = 0;
    for (const Color& c : faces)
        if (size_t n = counts[{c.r, c.g, c.b, c.a}]; n > best_count) best = c, best_count = n;
    return best;
}

}  // namespace csgray::freecad::reading
