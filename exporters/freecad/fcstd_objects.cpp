#include "exporters/freecad/fcstd_objects.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <unordered_set>

#include "exporters/tree_walk.h"

namespace csgray::exporters::freecad {

namespace {

const char* kLength = "App::PropertyLength";

// FreeCAD's identifier rule (Base::Tools::getIdentifier): letters, digits and '_', not
// starting with a digit; anything else would be renamed by FreeCAD on load and break links.
std::string identifier(const std::string& s) {
    std::string id;
    for (unsigned char c : s) id += (std::isalnum(c) || c == '_') && c < 128 ? char(c) : '_';
    if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "_" + id;
    return id;
}

// FreeCAD's own scheme for repeated names: "Box", "Box001", "Box002"...
class Names {
public:
    std::string take(const std::string& base) {
        for (uint32_t& n = next_[base];; ++n) {
            std::string candidate = base;
            if (n > 0) {
                char digits[16];
                std::snprintf(digits, sizeof digits, "%03u", n);
                candidate += digits;
            }
            if (used_.insert(candidate).second) {
                ++n;
                return candidate;
            }
        }
    }

private:
    std::unordered_set<std::string> used_;
    std::unordered_map<std::string, uint32_t> next_;
};

// csgray's FreeCAD importer names a leaf "Name (Label)" when the two differ: split it back, so a
// FreeCAD -> csgray -> FreeCAD trip keeps both.
void split_name_label(const std::string& object, std::string& name, std::string& label) {
    name = label = object;
    const size_t open = object.find(" (");
    if (open == std::string::npos || object.back() != ')' || open == 0) return;
    const std::string first = object.substr(0, open);
    if (identifier(first) != first) return;
    name = first;
    label = object.substr(open + 2, object.size() - open - 3);
}

bool close_to(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)); }

Vec3 translation_of(const Affine& a) { return {a.m[0][3], a.m[1][3], a.m[2][3]}; }

// Fills type, dimensions and placement; false when only a stored BRep can hold the shape.
bool parametric(const Primitive& p, FcObject& o) {
    const Vec3 t = translation_of(p.transform);
    Matrix3 r;
    Vec3 d;
    switch (p.kind) {
        case PrimitiveKind::Box: {
            if (!split_rotation_scale(p.transform, r, d)) return false;
            // A negative scale mirrors [0,1] onto [d,0]: the same box, started at d.
            const Vec3 start{std::min(d.x, 0.0), std::min(d.y, 0.0), std::min(d.z, 0.0)};
            o.type = "Part::Box";
            o.floats = {{"Length", kLength, std::fabs(d.x)}, {"Width", kLength, std::fabs(d.y)}, {"Height", kLength, std::fabs(d.z)}};
            o.placement = {t + rotate(r, start), quaternion_of(r)};
            return true;
        }
        case PrimitiveKind::Sphere: {
            Vec3 radii;
            ellipsoid_axes(p.transform, r, radii);
            o.placement = {t, quaternion_of(r)};
            if (close_to(radii.x, radii.y) && close_to(radii.y, radii.z)) {
                o.type = "Part::Sphere";
                o.floats = {{"Radius", kLength, (radii.x + radii.y + radii.z) / 3}};
            } else {
                o.type = "Part::Ellipsoid";  // Radius1 along local z, Radius2 along x, Radius3 along y
                o.floats = {{"Radius1", kLength, radii.z}, {"Radius2", kLength, radii.x}, {"Radius3", kLength, radii.y}};
            }
            return true;
        }
        case PrimitiveKind::Cone: {
            if (!split_rotation_scale(p.transform, r, d) || !close_to(std::fabs(d.x), std::fabs(d.y))) return false;
            const double s = std::fabs(d.x);  // a mirror across the axis leaves a solid of revolution alone
            double bottom = p.cone_r0 * s, top = p.cone_r1 * s, height = d.z;
            Vec3 start = t;
            if (height < 0) {  // mirrored along the axis: the same frustum upside down, from z = d.z
                std::swap(bottom, top);
                start = t + rotate(r, {0, 0, height});
                height = -height;
            }
            o.placement = {start, quaternion_of(r)};
            if (bottom == top) {
                o.type = "Part::Cylinder";
                o.floats = {{"Radius", kLength, bottom}, {"Height", kLength, height}};
            } else {
                o.type = "Part::Cone";
                o.floats = {{"Radius1", kLength, bottom}, {"Radius2", kLength, top}, {"Height", kLength, height}};
            }
            return true;
        }
        case PrimitiveKind::Torus: {
            if (!split_rotation_scale(p.transform, r, d)) return false;
            const double s = std::fabs(d.x);
            if (!close_to(s, std::fabs(d.y)) || !close_to(s, std::fabs(d.z))) return false;
            o.type = "Part::Torus";
            o.floats = {{"Radius1", kLength, s}, {"Radius2", kLength, s * p.torus_minor}};
            o.placement = {t, quaternion_of(r)};
            return true;
        }
        case PrimitiveKind::ConvexPolyhedron:
        case PrimitiveKind::Mesh: return false;
    }
    return false;
}

const char* default_name(const FcObject& o, PrimitiveKind kind) {
    switch (kind) {
        case PrimitiveKind::ConvexPolyhedron: return "Polyhedron";
        case PrimitiveKind::Mesh: return "Mesh";
        case PrimitiveKind::Box: return o.type == "Part::Feature" ? "Parallelepiped" : "Box";
        default: break;
    }
    if (o.type == "Part::Feature") return kind == PrimitiveKind::Torus ? "Torus" : "Cone";  // a sheared one
    return o.type.c_str() + 6;  // "Part::Cylinder" -> "Cylinder", as FreeCAD names new objects
}

}  // namespace

Status plan_document(const Tree& tree, FcPlan& plan) {
    plan = {};
    for (const Primitive& p : tree.primitives)
        if ((p.kind == PrimitiveKind::ConvexPolyhedron && p.shape >= tree.polyhedra.size()) ||
            (p.kind == PrimitiveKind::Mesh && p.shape >= tree.meshes.size()))
            return Status::error(p.where, "a primitive refers to a missing shape");
    // Provenance names first, so a generated "Box001" never takes a name the input gave.
    Names names;
    std::vector<std::string> given(tree.primitives.size()), labels(tree.primitives.size());
    for (size_t i = 0; i < tree.primitives.size(); ++i) {
        if (tree.primitives[i].where.object.empty()) continue;
        std::string name;
        split_name_label(tree.primitives[i].where.object, name, labels[i]);
        given[i] = names.take(identifier(name));
    }

    std::vector<std::vector<uint32_t>> operands{{}};  // object indices per open operation; [0]: the top
    auto add = [&](FcObject o) {
        plan.objects.push_back(std::move(o));
        return uint32_t(plan.objects.size() - 1);
    };
    // FreeCAD draws only the top object of a boolean, in its own colour: the base's, so that a
    // coloured model keeps its colour on what FreeCAD shows (its GUI maps the operands' colours
    // onto the result's faces only when it recomputes the boolean itself).
    auto take_color = [](FcObject& o, const FcObject& base) {
        o.has_color = base.has_color;
        o.color = base.color;
    };
    auto boolean = [&](const char* type, const char* base_name, const std::vector<uint32_t>& shapes) {
        FcObject o;
        o.type = type;
        o.name = o.label = names.take(base_name);
        for (uint32_t s : shapes) {
            plan.objects[s].visible = false;
            o.shapes.push_back(plan.objects[s].name);
        }
        o.dependencies = o.shapes;
        take_color(o, plan.objects[shapes[0]]);
        return add(std::move(o));
    };
    Status broken;
    Status st = walk_tree(
        tree,
        [&](uint32_t node, uint32_t) {
            const TreeNode& n = tree.nodes[node];
            if (n.kind != NodeKind::Leaf) {
                operands.emplace_back();
                return;
            }
            const Primitive& p = tree.primitives[n.primitive];
            FcObject o;
            if (!parametric(p, o)) {
                o.type = "Part::Feature";
                o.brep_primitive = n.primitive;
                o.shape_file = "PartShape" + std::to_string(++plan.brep_features) + ".brp";
            }
            o.name = given[n.primitive].empty() ? names.take(default_name(o, p.kind)) : given[n.primitive];
            o.label = labels[n.primitive].empty() ? o.name : labels[n.primitive];
            if (!p.where.file.empty()) o.label2 = SourceLocation{p.where.file, p.where.line, p.where.column, ""}.to_string();
            o.has_color = p.has_color, o.color = p.color;
            operands.back().push_back(add(std::move(o)));
        },
        [&](uint32_t node, uint32_t) {
            std::vector<uint32_t> kids = std::move(operands.back());
            operands.pop_back();
            if (kids.empty()) {  // breaks the Tree invariant; reported after the walk
                if (broken.ok) broken = Status::error({}, "operation node " + std::to_string(node) + " has no children");
                return;
            }
            uint32_t result = kids[0];
            const NodeKind kind = tree.nodes[node].kind;
            if (kids.size() > 1 && kind == NodeKind::Union) result = boolean("Part::MultiFuse", "Fusion", kids);
            if (kids.size() > 1 && kind == NodeKind::Intersection) result = boolean("Part::MultiCommon", "Common", kids);
            if (kids.size() > 1 && kind == NodeKind::Difference) {
                uint32_t tool = kids[1];
                if (kids.size() > 2) tool = boolean("Part::MultiFuse", "Fusion", std::vector<uint32_t>(kids.begin() + 1, kids.end()));
                FcObject cut;
                cut.type = "Part::Cut";
                cut.name = cut.label = names.take("Cut");
                plan.objects[kids[0]].visible = plan.objects[tool].visible = false;
                cut.base = plan.objects[kids[0]].name, cut.tool = plan.objects[tool].name;
                cut.dependencies = {cut.base, cut.tool};
                take_color(cut, plan.objects[kids[0]]);
                result = add(std::move(cut));
            }
            operands.back().push_back(result);
        });
    if (!st.ok) return st;
    // FreeCAD names its colour-list data files DiffuseColor, DiffuseColor1, ...
    size_t lists = 0;
    for (FcObject& o : plan.objects)
        if (o.has_color) o.diffuse_file = "DiffuseColor" + (lists++ ? std::to_string(lists - 1) : std::string());
    return broken;
}

}  // namespace csgray::exporters::freecad
