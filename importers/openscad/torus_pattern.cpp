#include "importers/openscad/torus_pattern.h"

#include <cmath>

#include "importers/openscad/csg_nodes.h"
#include "importers/openscad/csg_reader.h"

namespace csgray::openscad {
namespace {

bool is_full_turn(const Statement& extrude, const ReadContext& diag) {
    // OpenSCAD 2021.01's rotate_extrude parameters; `file` means a DXF profile, not a circle.
    Arguments args(extrude, {}, {"file", "layer", "origin", "scale", "convexity", "angle"}, diag);
    if (args.get("file")) return false;
    if (is_explicit_polygon(args.number("$fn").value_or(0))) return false;  // a polygonal ring
    const Value* angle = args.get("angle");
    if (!angle) return true;  // the default is 360
    // OpenSCAD clamps the angle to [-360, 360]; either end is the whole turn.
    return angle->kind == Value::Kind::Number && std::fabs(angle->number) >= 360;
}

std::optional<double> circle_radius(const Statement& circle, const ReadContext& diag) {
    Arguments args(circle, {"r"}, {"d"}, diag);
    if (is_explicit_polygon(args.number("$fn").value_or(0))) return std::nullopt;  // a polygonal tube
    std::optional<double> r = lookup_radius(args, diag, circle, "r", "d");
    if (!r || !std::isfinite(*r) || *r <= 0) return std::nullopt;
    return r;
}

// A pure translation in the profile plane (x radial, y becoming z): anything else would make
// an elliptic or tilted tube.
std::optional<Vec3> profile_offset(const Statement& multmatrix, const ReadContext& diag) {
    Affine m;
    if (!read_multmatrix(multmatrix, diag, m).ok) return std::nullopt;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (m.m[r][c] != (r == c ? 1.0 : 0.0)) return std::nullopt;
    if (m.m[2][3] != 0) return std::nullopt;
    return Vec3{m.m[0][3], m.m[1][3], 0};
}

}  // namespace

std::optional<TorusShape> match_torus(const Statement& extrude, const std::vector<NestedStatement>& body,
                                      const std::string& file) {
    // Silent: a candidate that does not match goes to openscad, which reports on it.
    const ReadContext diag{file, nullptr};
    if (!is_full_turn(extrude, diag)) return std::nullopt;
    // A circle directly below (centred on the axis: no hole) is never a torus, so the only
    // shape is multmatrix (a translation in the profile plane) over one circle.
    if (body.size() != 2 || body[0].depth != 1 || body[0].statement.name != "multmatrix" || body[1].depth != 2 ||
        body[1].statement.name != "circle")
        return std::nullopt;
    std::optional<Vec3> offset = profile_offset(body[0].statement, diag);
    if (!offset) return std::nullopt;
    std::optional<double> r = circle_radius(body[1].statement, diag);
    const double major = offset->x;
    if (!r || !std::isfinite(major) || !std::isfinite(offset->y) || major <= 0 || *r > major) return std::nullopt;
    TorusShape shape;
    shape.minor = *r / major;
    shape.local = Affine::translation({0, 0, offset->y}) * Affine::scaling({major, major, major});
    return shape;
}

}  // namespace csgray::openscad
