#include "importers/openscad/csg_nodes.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

#include "core/limits.h"
#include "importers/openscad/color_names.h"
#include "importers/openscad/csg_reader.h"

namespace csgray::openscad {

std::optional<double> lookup_radius(const Arguments& a, const ReadContext& diag, const Statement& s,
                                    std::string_view r_name, std::string_view d_name) {
    std::optional<double> d = a.number(d_name), r = a.number(r_name);
    if (d) {
        if (r)
            diag.warn(diag.at(s), "ignoring radius '" + std::string(r_name) + "' as diameter '" +
                                      std::string(d_name) + "' is given too");
        return *d / 2;
    }
    return r;
}

namespace {

void warn_empty(const Statement& s, const ReadContext& diag, const std::string& why) {
    diag.warn(diag.at(s), std::string(s.name) + " with " + why + " is empty, as in OpenSCAD");
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// "#rgb", "#rgba", "#rrggbb", "#rrggbbaa", as OpenSCAD's parse_hex_color accepts.
bool parse_hex_color(const std::string& s, float rgba[4]) {
    if (s.empty() || s[0] != '#') return false;
    size_t n = s.size() - 1;
    if (n != 3 && n != 4 && n != 6 && n != 8) return false;
    int width = n <= 4 ? 1 : 2;
    rgba[3] = 1;
    for (size_t ch = 0; ch < n / size_t(width); ++ch) {
        int v = 0;
        for (int k = 0; k < width; ++k) {
            int h = hex_digit(s[1 + ch * size_t(width) + size_t(k)]);
            if (h < 0) return false;
            v = v * 16 + h;
        }
        rgba[ch] = width == 1 ? float(v * 17) / 255.f : float(v) / 255.f;
    }
    return true;
}

// The tessellation as a leaf: a ConvexPolyhedron (always, up to rounding), else a mesh.
void set_faceted(Solid& out, const geometry::Facets& facets) {
    geometry::PolyhedronShape shape = geometry::make_polyhedron(facets.points, facets.faces);
    if (shape.kind == geometry::PolyhedronShape::Kind::Empty) {
        out.empty = true;
        return;
    }
    out.kind = shape.kind == geometry::PolyhedronShape::Kind::Convex ? PrimitiveKind::ConvexPolyhedron : PrimitiveKind::Mesh;
    out.local = Affine{};
    out.polyhedron = std::move(shape);
    out.empty = false;
}

}  // namespace

Resolution read_resolution(const Arguments& a) {
    Resolution res;
    if (auto v = a.number("$fn")) res.fn = *v;
    if (auto v = a.number("$fa")) res.fa = *v;
    if (auto v = a.number("$fs")) res.fs = *v;
    return res;
}

Status read_cube(const Statement& s, const ReadContext& diag, Solid& out) {
    Arguments a(s, {"size", "center"}, {}, diag);
    Vec3 size{1, 1, 1};
    if (const Value* v = a.get("size")) {
        if (v->kind == Value::Kind::Number) {
            size = {v->number, v->number, v->number};
        } else if (auto v3 = as_vec3(*v)) {
            size = *v3;
        } else if (v->kind != Value::Kind::Undef) {
            diag.warn(diag.at(*v), "cube size is neither a number nor a vector of 3 numbers; using 1, as OpenSCAD does");
        }
    }
    out = Solid{};
    out.kind = PrimitiveKind::Box;
    if (!(size.x > 0 && size.y > 0 && size.z > 0) || !is_finite(size)) {
        warn_empty(s, diag, "a non-positive or non-finite size");
        return Status::success();
    }
    Vec3 origin = a.flag("center") ? size * -0.5 : Vec3{};
    out.local = Affine::translation(origin) * Affine::scaling(size);
    out.empty = false;
    return Status::success();
}

Status read_sphere(const Statement& s, const ReadContext& diag, Solid& out, bool faceted) {
    Arguments a(s, {"r"}, {"d"}, diag);
    double r = lookup_radius(a, diag, s, "r", "d").value_or(1);
    out = Solid{};
    out.kind = PrimitiveKind::Sphere;
    if (!(r > 0) || !std::isfinite(r)) {
        warn_empty(s, diag, "a non-positive or non-finite radius");
        return Status::success();
    }
    out.local = Affine::scaling({r, r, r});
    out.empty = false;
    const Resolution res = read_resolution(a);
    if (faceted || is_explicit_polygon(res.fn)) {
        const int fragments = openscad_fragments(r, res.fn, res.fs, res.fa);
        const int rings = geometry::openscad_sphere_rings(fragments);
        // Checked before a single point exists: `sphere($fn=1e6)` alone would be 5e11 quads.
        if (Status lim = check_mesh_triangles(diag.limits, 2 * uint64_t(fragments) * uint64_t(rings), diag.at(s)); !lim.ok) return lim;
        set_faceted(out, geometry::openscad_sphere(r, fragments));
    }
    return Status::success();
}

Status read_cylinder(const Statement& s, const ReadContext& diag, Solid& out, bool faceted) {
    Arguments a(s, {"h", "r1", "r2", "center"}, {"r", "d", "d1", "d2"}, diag);
    double h = a.number("h").value_or(1);
    std::optional<double> r = lookup_radius(a, diag, s, "r", "d");
    std::optional<double> r1 = lookup_radius(a, diag, s, "r1", "d1");
    std::optional<double> r2 = lookup_radius(a, diag, s, "r2", "d2");
    if (r && (r1 || r2)) diag.warn(diag.at(s), "cylinder parameters are ambiguous: r1/r2 override r");
    double lo = 1, hi = 1;  // radius at z = 0 and at z = h
    if (r) lo = hi = *r;
    if (r1) lo = *r1;
    if (r2) hi = *r2;
    out = Solid{};
    out.kind = PrimitiveKind::Cone;
    // The conditions of OpenSCAD's PrimitiveNode::createGeometry; NaN fails them all.
    if (!(h > 0) || !std::isfinite(h)) {
        warn_empty(s, diag, "a non-positive or non-finite height");
        return Status::success();
    }
    if (!(lo >= 0 && hi >= 0 && (lo > 0 || hi > 0)) || !std::isfinite(lo) || !std::isfinite(hi)) {
        warn_empty(s, diag, "negative, non-finite or two zero radii");
        return Status::success();
    }
    double rmax = std::max(lo, hi);
    out.local = Affine::translation({0, 0, a.flag("center") ? -h / 2 : 0}) * Affine::scaling({rmax, rmax, h});
    out.cone_r0 = lo / rmax;
    out.cone_r1 = hi / rmax;
    out.empty = false;
    const Resolution res = read_resolution(a);
    if (faceted || is_explicit_polygon(res.fn)) {
        // primitives.cc: circles of r1 at z1 and r2 at z2, fragments from max(r1, r2); a zero
        // radius is one apex point.
        const int fragments = openscad_fragments(rmax, res.fn, res.fs, res.fa);
        if (Status lim = check_mesh_triangles(diag.limits, 4 * uint64_t(fragments), diag.at(s)); !lim.ok) return lim;
        const double z1 = a.flag("center") ? -h / 2 : 0, z2 = a.flag("center") ? h / 2 : h;
        set_faceted(out, geometry::openscad_cylinder(lo, hi, z1, z2, fragments));
    }
    return Status::success();
}

Status read_polyhedron(const Statement& s, const ReadContext& diag, Solid& out) {
    Arguments a(s, {"points", "faces", "convexity"}, {"triangles"}, diag);
    out = Solid{};
    const Value* pts = a.get("points");
    if (!pts || pts->kind != Value::Kind::Vector)
        return Status::error(pts ? diag.at(*pts) : diag.at(s), "polyhedron points must be a vector of [x, y, z] points");
    std::vector<Vec3> points;
    points.reserve(pts->items.size());
    for (size_t i = 0; i < pts->items.size(); ++i) {
        const Value& p = pts->items[i];
        auto v = as_vec3(p);
        if (!v) return Status::error(diag.at(p), "polyhedron point " + std::to_string(i) + " is not a vector of 3 numbers");
        if (!is_finite(*v)) return Status::error(diag.at(p), "polyhedron point " + std::to_string(i) + " is not finite");
        points.push_back(*v);
    }
    const Value* faces = a.get("faces");
    if (!faces || faces->kind == Value::Kind::Undef) faces = a.get("triangles");  // before 2014.03
    if (!faces || faces->kind == Value::Kind::Undef) {
        diag.warn(diag.at(s), "polyhedron has no faces; it is empty");
        return Status::success();
    }
    if (faces->kind != Value::Kind::Vector)
        return Status::error(diag.at(*faces), "polyhedron faces must be a vector of faces");
    geometry::PolyhedronFaces pf;
    pf.starts.push_back(0);
    // A malformed face is OpenSCAD 2021.01's warning, not an error (PolyhedronNode::createGeometry):
    // an index out of range is dropped from its face ("Point index 9 is out of bounds (from
    // faces[3][2])"), and a face left with fewer than 3 points is dropped with the polygon. Checked
    // with openscad -o x.stl: the model goes on with the remaining faces, open if they do not close.
    size_t dropped_faces = 0;
    for (size_t f = 0; f < faces->items.size(); ++f) {
        const Value& face = faces->items[f];
        const std::string which = "polyhedron face " + std::to_string(f);
        if (face.kind != Value::Kind::Vector) {
            diag.warn(diag.at(face), which + " is not a vector of point indices; dropped");
            ++dropped_faces;
            continue;
        }
        const size_t start = pf.indices.size();
        for (size_t k = 0; k < face.items.size(); ++k) {
            const Value& idx = face.items[k];
            const std::string from = " (from faces[" + std::to_string(f) + "][" + std::to_string(k) + "]); dropped, as OpenSCAD does";
            if (idx.kind != Value::Kind::Number || !std::isfinite(idx.number) || idx.number != std::floor(idx.number)) {
                diag.warn(diag.at(idx), "point index is not an integer" + from);
                continue;
            }
            if (!(idx.number >= 0 && idx.number < double(points.size()))) {
                diag.warn(diag.at(idx), "point index " + format_number(idx.number) + " is out of bounds (0 to " +
                                            std::to_string(points.size()) + ")" + from);
                continue;
            }
            pf.indices.push_back(uint32_t(idx.number));
        }
        if (pf.indices.size() - start < 3) {
            pf.indices.resize(start);
            ++dropped_faces;
            continue;
        }
        pf.starts.push_back(uint32_t(pf.indices.size()));
    }
    if (dropped_faces > 0)
        diag.warn(diag.at(s), std::to_string(dropped_faces) + " polyhedron face(s) with fewer than 3 valid points dropped "
                                                             "(OpenSCAD: \"PolySet has degenerate polygons\")");
    if (pf.starts.size() < 2) {
        diag.warn(diag.at(s), faces->items.empty() ? "polyhedron has no faces; it is empty"
                                                   : "polyhedron has no valid faces; it is empty");
        return Status::success();
    }
    out.polyhedron = geometry::make_polyhedron(points, pf);
    for (std::string& w : out.polyhedron.warnings) diag.warn(diag.at(s), std::move(w));
    out.polyhedron.warnings.clear();
    switch (out.polyhedron.kind) {
        case geometry::PolyhedronShape::Kind::Empty: return Status::success();
        case geometry::PolyhedronShape::Kind::Convex: out.kind = PrimitiveKind::ConvexPolyhedron; break;
        case geometry::PolyhedronShape::Kind::Mesh: out.kind = PrimitiveKind::Mesh; break;
    }
    out.empty = false;
    return Status::success();
}

Status read_multmatrix(const Statement& s, const ReadContext& diag, Affine& out) {
    Arguments a(s, {"m"}, {}, diag);
    double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    const Value* v = a.get("m");
    if (!v || v->kind != Value::Kind::Vector) {
        diag.warn(v ? diag.at(*v) : diag.at(s), "multmatrix has no matrix; using the identity, as OpenSCAD does");
    } else {
        // OpenSCAD keeps the identity's entry wherever a row or an entry is missing or no number.
        for (size_t i = 0; i < std::min<size_t>(4, v->items.size()); ++i) {
            const Value& row = v->items[i];
            for (size_t j = 0; row.kind == Value::Kind::Vector && j < std::min<size_t>(4, row.items.size()); ++j) {
                const Value& e = row.items[j];
                if (e.kind != Value::Kind::Number) {
                    diag.warn(diag.at(e), "ignoring a matrix entry that is not a number");
                    continue;
                }
                if (!std::isfinite(e.number)) return Status::error(diag.at(e), "multmatrix entry is not finite");
                m[i][j] = e.number;
            }
        }
    }
    double w = m[3][3];
    if (w != 1.0) {
        for (auto& row : m)
            for (double& x : row) x /= w;
        for (auto& row : m)
            for (double x : row)
                if (!std::isfinite(x))
                    return Status::error(diag.at(s), "multmatrix is not finite after dividing by m[3][3] = " + format_number(w));
    }
    if (m[3][0] != 0 || m[3][1] != 0 || m[3][2] != 0)
        diag.warn(diag.at(s), "ignoring the projective part of multmatrix's last row, as OpenSCAD's renderer does");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) out.m[i][j] = m[i][j];
    return Status::success();
}

std::optional<Color> read_color(const Statement& s, const ReadContext& diag) {
    Arguments a(s, {"c", "alpha"}, {}, diag);
    float rgba[4] = {-1, -1, -1, 1};  // OpenSCAD's "no colour"
    const Value* c = a.get("c");
    if (c && c->kind == Value::Kind::Vector) {
        // Missing channels are 1 and non-numbers 0, as in OpenSCAD's ColorModule.
        for (size_t i = 0; i < 4; ++i) {
            if (i >= c->items.size()) rgba[i] = 1;
            else rgba[i] = c->items[i].kind == Value::Kind::Number ? float(c->items[i].number) : 0.f;
        }
    } else if (c && c->kind == Value::Kind::String) {
        // Names first, then "#rrggbb", as in OpenSCAD's ColorModule.
        if (!named_color(c->text, rgba) && !parse_hex_color(c->text, rgba))
            diag.warn(diag.at(*c), "ignoring unknown colour \"" + c->text + "\"");
    } else if (c && c->kind != Value::Kind::Undef) {
        diag.warn(diag.at(*c), "ignoring a colour that is neither a vector nor a string");
    }
    if (auto alpha = a.number("alpha")) rgba[3] = float(*alpha);
    for (float x : rgba)
        if (!(x >= 0)) return std::nullopt;
    if (std::any_of(rgba, rgba + 4, [](float x) { return x > 1; })) {
        diag.warn(diag.at(s), "colour channels above 1 are clamped to 1");
        for (float& x : rgba) x = std::min(x, 1.f);
    }
    return Color{rgba[0], rgba[1], rgba[2], rgba[3]};
}

}  // namespace csgray::openscad
