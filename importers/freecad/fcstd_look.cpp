// FreeCAD's look of a shown object, from its view provider in GuiDocument.xml (0.20/0.21,
// PartGui::ViewProviderPartExt): ShapeColor, Transparency (0-100) and DiffuseColor, the colours
// FreeCAD actually draws: one entry colours the whole shape, one per face (in TopExp::MapShapes
// order, brep_mesh.h) colours each face. Colours are App::Color::getPackedValue,
// r << 24 | g << 16 | b << 8 | a, where FreeCAD before 1.0 keeps transparency (0 = opaque) in a.
// FreeCAD 1.0 saves neither ShapeColor nor DiffuseColor: its view providers keep one
// ShapeAppearance (App::PropertyMaterialList), one material for the whole shape or one per face
// in the same order, each with its diffuse colour and its own transparency (0..1); where a file
// has both (hand-made), ShapeAppearance is what 1.0 draws.
#include <algorithm>
#include <array>
#include <cmath>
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

// One colour for the whole shape (keeping `look`'s alpha when `keep_alpha`: DiffuseColor's own
// alpha is not what FreeCAD before 1.0 draws, its Transparency is), or a colour per face.
void apply_colors(Look& look, std::vector<Color> colors, bool keep_alpha) {
    if (colors.empty()) return;
    // All alike is one colour too (FreeCAD writes that after a Transparency change).
    if (std::all_of(colors.begin(), colors.end(), [&](const Color& c) { return same(c, colors[0]); })) {
        const float alpha = look.color.a;
        look.color = colors[0];
        if (keep_alpha && colors.size() == 1) look.color.a = alpha;
        look.faces.clear();
    } else {
        look.faces = std::move(colors);
    }
}

// App::PropertyMaterialList's data file (App/PropertyStandard.cpp, SaveDocFile): a uint32
// count, then per material its ambient, diffuse, specular and emissive colours (packed uint32)
// and its shininess and transparency (float), little-endian; FreeCAD 1.0 (version="3") then adds
// three strings per material, which csgray does not need. A file without the version attribute
// from 1.0's development builds starts with a negative int32 before the count.
bool read_materials(const std::string& bytes, bool versioned, std::vector<Color>& colors) {
    ByteReader r(bytes);
    uint32_t count = 0;
    if (!r.get(count)) return false;
    if (!versioned && int32_t(count) < 0 && !r.get(count)) return false;
    if (!r.fits(count, 24)) return false;
    colors.resize(count);
    for (Color& c : colors) {
        uint32_t ambient = 0, diffuse = 0, specular = 0, emissive = 0;
        float shininess = 0, transparency = 0;
        r.get(ambient), r.get(diffuse), r.get(specular), r.get(emissive), r.get(shininess), r.get(transparency);
        c = unpack(diffuse);
        c.a = std::isfinite(transparency) ? 1.f - std::clamp(transparency, 0.f, 1.f) : 1.f;
    }
    return true;
}

}  // namespace

Look Reader::look_of(size_t i) const {
    auto it = looks.find(doc.objects[i].name);
    return it != looks.end() ? it->second : Look{};
}

void Reader::read_look(pugi::xml_node vp) {
    const std::string object = vp.attribute("name").value();
    Look look;
    bool any = false;
    std::string diffuse_file, appearance_file;
    bool appearance_versioned = false;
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
        } else if (name == "ShapeAppearance") {
            pugi::xml_node list = p.child("MaterialList");
            appearance_file = list.attribute("file").value();
            appearance_versioned = bool(list.attribute("version"));
        }
    }
    // A data file that cannot be read leaves the look as it was, with a warning naming it.
    auto data_file = [&](const std::string& file, const std::string& property, std::string& bytes) {
        if (file.empty() || !archive.has(file)) return false;
        Status st = archive.read(file, bytes);
        if (st.ok) return true;
        if (warnings) warnings->push_back(Diagnostic::warning(st.where, st.message + "; its " + property + " ignored"));
        return false;
    };
    auto damaged = [&](const std::string& property, const std::string& file) {
        if (warnings)
            warnings->push_back(Diagnostic::warning({archive.path(), 0, 0, object},
                                                    property + " data '" + file + "' is shorter than its count; its colours ignored"));
    };
    // PropertyColorList's data file: a uint32 count, then that many packed colours, little-endian.
    if (std::string bytes; data_file(diffuse_file, "face colours", bytes)) {
        ByteReader r(bytes);
        uint32_t count = 0;
        if (!r.get(count) || !r.fits(count, 4)) {
            damaged("DiffuseColor", diffuse_file);
        } else {
            std::vector<Color> faces(count);
            for (Color& c : faces) {
                uint32_t packed = 0;
                r.get(packed);
                c = unpack(packed);
            }
            // One colour: FreeCAD draws it with the object's Transparency.
            if (count > 0) apply_colors(look, std::move(faces), true), any = true;
        }
    }
    if (std::string bytes; data_file(appearance_file, "appearance", bytes)) {
        std::vector<Color> materials;
        if (!read_materials(bytes, appearance_versioned, materials)) damaged("ShapeAppearance", appearance_file);
        else if (!materials.empty()) apply_colors(look, std::move(materials), false), any = true;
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
        Tessellation* t = nullptr;
        if (Status st = tessellated(i, t); !st.ok) return st;
        const BrepInfo& info = t->info;
        if (!info.has_solid || tessellated_mesh(*t).triangles.empty() ||
            info.triangle_faces.size() != tessellated_mesh(*t).triangles.size())
            return Status::success();
        if (look.faces.size() != info.faces) {
            // FreeCAD then keeps drawing the shape in its ShapeColor.
            warn(i, "its face colours (DiffuseColor or ShapeAppearance) are " + std::to_string(look.faces.size()) + " for " +
                        std::to_string(info.faces) + " faces; showing its ShapeColor");
            return Status::success();
        }
        TriangleMesh mesh = tessellated_mesh(*t);  // the plain leaf may want it too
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
