#include "importers/freecad/part_primitives.h"

#include <cmath>
#include <numbers>

namespace csgray::freecad {

namespace {

constexpr double kDeg = kPi / 180;

Plane plane(Vec3 n, double offset) {
    double l = length(n);
    return {n / l, offset / l};
}

// The axis-aligned box [lo, hi] as six planes, to close an otherwise unbounded wedge.
void add_box(std::vector<Plane>& planes, Vec3 lo, Vec3 hi) {
    for (int i = 0; i < 3; ++i) {
        Vec3 n;
        n[i] = 1;
        planes.push_back({n, hi[i]});
        planes.push_back({-n, -lo[i]});
    }
}

// Points of the region swept from the +x axis counter-clockwise (about +z) through `degrees`,
// inside the box [lo, hi]: one convex wedge up to 180 degrees, the union of two beyond.
uint32_t sector(LeafMaker& m, const Primitive& like, double degrees, Vec3 lo, Vec3 hi,
                const std::vector<Plane>& extra) {
    auto wedge = [&](double from, double to) {
        std::vector<Plane> planes = extra;
        add_box(planes, lo, hi);
        // Left of the ray at `from`, right of the ray at `to` (each a plane through the z axis).
        planes.push_back({{std::sin(from), -std::cos(from), 0}, 0});
        planes.push_back({{-std::sin(to), std::cos(to), 0}, 0});
        Primitive p = like;
        p.kind = PrimitiveKind::ConvexPolyhedron;
        p.shape = uint32_t(m.tree.polyhedra.size());
        m.tree.polyhedra.push_back(convex_from_planes(std::move(planes)));
        return m.leaf(p);
    };
    double a = degrees * kDeg;
    if (degrees <= 180) return wedge(0, a);
    uint32_t first = wedge(0, kPi);
    uint32_t second = wedge(kPi, a);
    return m.tree.add_operation(NodeKind::Union, {first, second});
}

uint32_t slab_only(LeafMaker& m, const Primitive& like, Vec3 lo, Vec3 hi) {
    std::vector<Plane> planes;
    add_box(planes, lo, hi);
    Primitive p = like;
    p.kind = PrimitiveKind::ConvexPolyhedron;
    p.shape = uint32_t(m.tree.polyhedra.size());
    m.tree.polyhedra.push_back(convex_from_planes(std::move(planes)));
    return m.leaf(p);
}

Status positive(const SourceLocation& where, const char* what, double v) {
    if (v > 0) return Status::success();
    return Status::error(where, std::string(what) + " must be positive, is " + std::to_string(v));
}

#define TRY(expr)                    \
    do {                             \
        Status st_ = (expr);         \
        if (!st_.ok) return st_;     \
    } while (0)

// The solid clipped to a sector and/or latitude band, all in the leaf's unit frame.
uint32_t clipped(LeafMaker& m, uint32_t solid, const Primitive& like, double angle, Vec3 lo, Vec3 hi,
                 bool band) {
    if (angle >= 360 && !band) return solid;
    uint32_t cut = angle >= 360 ? slab_only(m, like, lo, hi) : sector(m, like, angle, lo, hi, {});
    return m.tree.add_operation(NodeKind::Intersection, {solid, cut});
}

// Volume of the unit ball between heights z1 < z2 and within `angle` degrees of longitude.
double ball_band_volume(double z1, double z2, double angle) {
    return kPi * ((z2 - z1) - (z2 * z2 * z2 - z1 * z1 * z1) / 3) * angle / 360;
}

}  // namespace

ConvexPolyhedron convex_from_planes(std::vector<Plane> planes) {
    ConvexPolyhedron poly;
    double scale = 0;
    for (const Plane& p : planes) scale = std::fmax(scale, std::fabs(p.offset));
    double eps = 1e-9 * std::fmax(scale, 1.0);
    size_t n = planes.size();
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                const Vec3 &a = planes[i].normal, &b = planes[j].normal, &c = planes[k].normal;
                double det = dot(a, cross(b, c));
                if (std::fabs(det) < 1e-12) continue;
                Vec3 x = (cross(b, c) * planes[i].offset + cross(c, a) * planes[j].offset +
                          cross(a, b) * planes[k].offset) / det;
                bool inside = true;
                for (const Plane& p : planes)
                    if (dot(p.normal, x) > p.offset + eps) inside = false;
                if (!inside) continue;
                bool dup = false;
                for (const Vec3& v : poly.vertices)
                    if (length(v - x) <= eps) dup = true;
                if (!dup) poly.vertices.push_back(x);
            }
    poly.planes = std::move(planes);
    return poly;
}

bool is_part_primitive(const std::string& t) {
    return t == "Part::Box" || t == "Part::Cylinder" || t == "Part::Cone" || t == "Part::Sphere" ||
           t == "Part::Ellipsoid" || t == "Part::Torus" || t == "Part::Wedge" || t == "Part::Prism";
}

Status build_primitive(const FcObject& o, const Affine& to_world, const SourceLocation& where, LeafMaker& m,
                       PrimitiveResult& out) {
    Primitive like;
    like.where = where;
    out = {};
    const std::string& t = o.type;
    auto unmapped = [&](std::string why) {
        out.mapped = false;
        out.why_unmapped = std::move(why);
        return Status::success();
    };
    auto angle_in_range = [&](const char* name, double v, double lo, double hi) {
        if (v > lo && v <= hi) return Status::success();
        return Status::error(where, std::string(name) + " must be in (" + std::to_string(int(lo)) + ", " +
                                        std::to_string(int(hi)) + "], is " + std::to_string(v));
    };
    if (t == "Part::Box") {
        double l, w, h;
        TRY(read_float(o, "Length", where, l));
        TRY(read_float(o, "Width", where, w));
        TRY(read_float(o, "Height", where, h));
        TRY(positive(where, "Length", l));
        TRY(positive(where, "Width", w));
        TRY(positive(where, "Height", h));
        like.kind = PrimitiveKind::Box;
        like.transform = to_world * Affine::scaling({l, w, h});
        out.node = m.leaf(like);
        out.volume = l * w * h;
    } else if (t == "Part::Cylinder" || t == "Part::Cone") {
        double r0, r1, h, angle;
        if (t == "Part::Cylinder") {
            TRY(read_float(o, "Radius", where, r0));
            r1 = r0;
        } else {
            TRY(read_float(o, "Radius1", where, r0));
            TRY(read_float(o, "Radius2", where, r1));
        }
        TRY(read_float(o, "Height", where, h));
        TRY(read_float_or(o, "Angle", where, 360, angle));
        double first = 0, second = 0;
        TRY(read_float_or(o, "FirstAngle", where, 0, first));
        TRY(read_float_or(o, "SecondAngle", where, 0, second));
        if (first != 0 || second != 0) return unmapped("slanted end faces (FirstAngle/SecondAngle)");
        double rmax = std::fmax(r0, r1);
        if (r0 < 0 || r1 < 0) return Status::error(where, "radius must not be negative");
        TRY(positive(where, "Radius", rmax));
        TRY(positive(where, "Height", h));
        TRY(angle_in_range("Angle", angle, 0, 360));
        like.kind = PrimitiveKind::Cone;
        like.cone_r0 = r0 / rmax;
        like.cone_r1 = r1 / rmax;
        like.transform = to_world * Affine::scaling({rmax, rmax, h});
        uint32_t solid = m.leaf(like);
        out.node = clipped(m, solid, like, angle, {-1.01, -1.01, -0.01}, {1.01, 1.01, 1.01}, false);
        out.volume = kPi * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3 * angle / 360;
    } else if (t == "Part::Sphere" || t == "Part::Ellipsoid") {
        Vec3 radii;
        if (t == "Part::Sphere") {
            double r;
            TRY(read_float(o, "Radius", where, r));
            TRY(positive(where, "Radius", r));
            radii = {r, r, r};
        } else {
            // Radius1 is the polar (z) semi-axis, Radius2 the x one, Radius3 the y one (0: as Radius2).
            double r1, r2, r3;
            TRY(read_float(o, "Radius1", where, r1));
            TRY(read_float(o, "Radius2", where, r2));
            TRY(read_float_or(o, "Radius3", where, 0, r3));
            TRY(positive(where, "Radius1", r1));
            TRY(positive(where, "Radius2", r2));
            if (r3 < 1e-7) r3 = r2;  // FreeCAD's own "0 means Radius2" rule
            radii = {r2, r3, r1};
        }
        double a1, a2, a3;
        TRY(read_float_or(o, "Angle1", where, -90, a1));
        TRY(read_float_or(o, "Angle2", where, 90, a2));
        TRY(read_float_or(o, "Angle3", where, 360, a3));
        if (!(a1 >= -90 && a2 <= 90 && a1 < a2))
            return Status::error(where, "Angle1 and Angle2 must satisfy -90 <= Angle1 < Angle2 <= 90");
        TRY(angle_in_range("Angle3", a3, 0, 360));
        like.kind = PrimitiveKind::Sphere;
        // FreeCAD cuts the ball, then scales it: the cuts live in the unit frame too.
        like.transform = to_world * Affine::scaling(radii);
        uint32_t solid = m.leaf(like);
        double z1 = std::sin(a1 * kDeg), z2 = std::sin(a2 * kDeg);
        bool band = a1 > -90 || a2 < 90;
        Vec3 lo{-1.01, -1.01, a1 > -90 ? z1 : -1.01}, hi{1.01, 1.01, a2 < 90 ? z2 : 1.01};
        out.node = clipped(m, solid, like, a3, lo, hi, band);
        out.volume = ball_band_volume(z1, z2, a3) * radii.x * radii.y * radii.z;
    } else if (t == "Part::Torus") {
        double r1, r2, a1, a2, a3;
        TRY(read_float(o, "Radius1", where, r1));
        TRY(read_float(o, "Radius2", where, r2));
        TRY(read_float_or(o, "Angle1", where, -180, a1));
        TRY(read_float_or(o, "Angle2", where, 180, a2));
        TRY(read_float_or(o, "Angle3", where, 360, a3));
        TRY(positive(where, "Radius1", r1));
        TRY(positive(where, "Radius2", r2));
        TRY(angle_in_range("Angle3", a3, 0, 360));
        if (a1 > -180 || a2 < 180) return unmapped("a partial tube profile (Angle1/Angle2)");
        if (r2 > r1) return unmapped("a spindle torus (Radius2 > Radius1)");
        like.kind = PrimitiveKind::Torus;
        like.torus_minor = r2 / r1;
        like.transform = to_world * Affine::scaling({r1, r1, r1});
        uint32_t solid = m.leaf(like);
        double e = (1 + like.torus_minor) * 1.01, z = like.torus_minor * 1.01;
        out.node = clipped(m, solid, like, a3, {-e, -e, -z}, {e, e, z}, false);
        out.volume = 2 * kPi * kPi * r1 * r2 * r2 * a3 / 360;
    } else if (t == "Part::Prism") {
        long n;
        double r, h, first = 0, second = 0;
        TRY(read_int(o, "Polygon", where, n));
        TRY(read_float(o, "Circumradius", where, r));
        TRY(read_float(o, "Height", where, h));
        TRY(read_float_or(o, "FirstAngle", where, 0, first));
        TRY(read_float_or(o, "SecondAngle", where, 0, second));
        if (n < 3 || n > 100000) return Status::error(where, "Polygon must have 3 to 100000 sides, has " + std::to_string(n));
        TRY(positive(where, "Circumradius", r));
        TRY(positive(where, "Height", h));
        if (first != 0 || second != 0) return unmapped("slanted end faces (FirstAngle/SecondAngle)");
        // FreeCAD's regular polygon has its first corner on +x; each edge's outward normal
        // points at the edge's middle.
        ConvexPolyhedron poly;
        double apothem = r * std::cos(kPi / double(n));
        for (long i = 0; i < n; ++i) {
            double mid = (2 * double(i) + 1) * kPi / double(n), c = 2 * kPi * double(i) / double(n);
            poly.planes.push_back({{std::cos(mid), std::sin(mid), 0}, apothem});
            poly.vertices.push_back({r * std::cos(c), r * std::sin(c), 0});
            poly.vertices.push_back({r * std::cos(c), r * std::sin(c), h});
        }
        poly.planes.push_back({{0, 0, 1}, h});
        poly.planes.push_back({{0, 0, -1}, 0});
        like.kind = PrimitiveKind::ConvexPolyhedron;
        like.transform = to_world;
        like.shape = uint32_t(m.tree.polyhedra.size());
        m.tree.polyhedra.push_back(std::move(poly));
        out.node = m.leaf(like);
        out.volume = 0.5 * double(n) * r * r * std::sin(2 * kPi / double(n)) * h;
    } else if (t == "Part::Wedge") {
        // Two rectangles in the planes y = Ymin ([Xmin,Xmax] x [Zmin,Zmax]) and y = Ymax
        // ([X2min,X2max] x [Z2min,Z2max]); the four sides are planes because each bound varies
        // linearly with y.
        const char* names[10] = {"Xmin", "Ymin", "Zmin", "X2min", "Z2min", "Xmax", "Ymax", "Zmax", "X2max", "Z2max"};
        double v[10];
        for (int i = 0; i < 10; ++i) TRY(read_float(o, names[i], where, v[i]));
        double xmin = v[0], ymin = v[1], zmin = v[2], x2min = v[3], z2min = v[4];
        double xmax = v[5], ymax = v[6], zmax = v[7], x2max = v[8], z2max = v[9];
        double dy = ymax - ymin;
        if (!(dy > 0 && xmax > xmin && zmax > zmin && x2max >= x2min && z2max >= z2min))
            return Status::error(where, "wedge bounds are inverted (need Ymax > Ymin, Xmax > Xmin, Zmax > Zmin, "
                                        "X2max >= X2min, Z2max >= Z2min)");
        ConvexPolyhedron poly;
        poly.planes = {plane({0, -1, 0}, -ymin), plane({0, 1, 0}, ymax),
                       plane({-dy, x2min - xmin, 0}, -dy * xmin + (x2min - xmin) * ymin),
                       plane({dy, -(x2max - xmax), 0}, dy * xmax - (x2max - xmax) * ymin),
                       plane({0, z2min - zmin, -dy}, -dy * zmin + (z2min - zmin) * ymin),
                       plane({0, -(z2max - zmax), dy}, dy * zmax - (z2max - zmax) * ymin)};
        for (double x : {xmin, xmax})
            for (double z : {zmin, zmax}) poly.vertices.push_back({x, ymin, z});
        for (double x : {x2min, x2max})
            for (double z : {z2min, z2max}) poly.vertices.push_back({x, ymax, z});
        like.kind = PrimitiveKind::ConvexPolyhedron;
        like.transform = to_world;
        like.shape = uint32_t(m.tree.polyhedra.size());
        m.tree.polyhedra.push_back(std::move(poly));
        out.node = m.leaf(like);
        // The section's area is quadratic in y, so Simpson's rule is exact.
        double a0 = (xmax - xmin) * (zmax - zmin), a1 = (x2max - x2min) * (z2max - z2min);
        double am = 0.25 * ((xmax - xmin) + (x2max - x2min)) * ((zmax - zmin) + (z2max - z2min));
        out.volume = dy / 6 * (a0 + 4 * am + a1);
    } else {
        return Status::error(where, "not a Part primitive: " + t);
    }
    out.mapped = true;
    return Status::success();
}

}  // namespace csgray::freecad
