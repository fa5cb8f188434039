#include "oracle/primitive_crossings.h"

#include <algorithm>
#include <cmath>

#include "oracle/torus_line.h"
#include "oracle/triangle_line.h"

namespace csgray::oracle {

namespace {

Vec3 xyz(const kernel::vec4& v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

// Roots of a t^2 + 2 half_b t + c, smaller first, for a != 0 and disc = half_b^2 - a c > 0.
// The two-formula form avoids the cancellation of (-b + sqrt(disc)) when b*b dwarfs a*c;
// disc > 0 makes q nonzero.
void quadratic_roots(double a, double half_b, double c, double disc, double& t0, double& t1) {
    double q = -(half_b + std::copysign(std::sqrt(disc), half_b));
    double r0 = q / a, r1 = c / q;
    t0 = std::min(r0, r1);
    t1 = std::max(r0, r1);
}

// Barycentric slack of the mesh crossing test (relative, so scale-free).
constexpr double kEdgeSlack = 1e-9;

// [lo, hi] along the line; ends may be infinite.
struct Piece {
    double lo, hi;
};

}  // namespace

LineInterval clip_half_spaces(std::span<const HalfSpace> planes, Vec3 o, Vec3 d) {
    LineInterval r;
    r.t_in = -kInfinity;
    r.t_out = kInfinity;
    for (const HalfSpace& h : planes) {
        double denom = dot(h.normal, d);
        double dist = dot(h.normal, o) - h.offset;  // > 0: o is outside this half-space
        if (denom == 0) {
            // Parallel: the whole line is on one side. The solid is closed, so a line lying
            // in the plane itself still counts as inside.
            if (dist > 0) return LineInterval{};
            continue;
        }
        double t = -dist / denom;
        if (denom < 0) {
            if (t > r.t_in) r.t_in = t, r.n_in = h.normal;
        } else {
            if (t < r.t_out) r.t_out = t, r.n_out = h.normal;
        }
    }
    if (r.empty()) return LineInterval{};
    return r;
}

LineInterval box_interval(Vec3 o, Vec3 d) {
    static const HalfSpace kCube[6] = {
        {{-1, 0, 0}, 0}, {{1, 0, 0}, 1}, {{0, -1, 0}, 0},
        {{0, 1, 0}, 1},  {{0, 0, -1}, 0}, {{0, 0, 1}, 1},
    };
    return clip_half_spaces(kCube, o, d);
}

LineInterval sphere_interval(Vec3 o, Vec3 d) {
    double a = dot(d, d), half_b = dot(o, d), c = dot(o, o) - 1;
    double disc = half_b * half_b - a * c;
    if (a == 0 || !(disc > 0)) return LineInterval{};
    LineInterval r;
    quadratic_roots(a, half_b, c, disc, r.t_in, r.t_out);
    r.n_in = o + d * r.t_in;  // the gradient of |x|^2 - 1, halved
    r.n_out = o + d * r.t_out;
    if (r.empty()) return LineInterval{};
    return r;
}

// The frustum is the slab 0 <= z <= 1 cut by the quadric x^2 + y^2 <= r(z)^2. The quadric alone
// is a double cone, and a line can meet it in one interval, in two half-lines (a line steeper
// than the cone passes through both nappes) or everywhere; inside the slab r(z) >= 0, so only
// the frustum's own nappe survives the cut and the result is a single interval.
LineInterval cone_interval(double r0, double r1, Vec3 o, Vec3 d) {
    static const HalfSpace kSlab[2] = {{{0, 0, -1}, 0}, {{0, 0, 1}, 1}};
    LineInterval slab = clip_half_spaces(kSlab, o, d);
    if (slab.empty()) return slab;

    double k = r1 - r0;
    // r(z(t)) = rho + sigma t; f(t) = x(t)^2 + y(t)^2 - r(z(t))^2 = a t^2 + 2 half_b t + c.
    double rho = r0 + k * o.z, sigma = k * d.z;
    double a = d.x * d.x + d.y * d.y - sigma * sigma;
    double half_b = o.x * d.x + o.y * d.y - rho * sigma;
    double c = o.x * o.x + o.y * o.y - rho * rho;

    Piece pieces[2];
    int count = 0;
    if (a == 0) {
        // Parallel to a generator (or to the axis of a cylinder): f is linear or constant.
        if (half_b == 0) {
            if (c <= 0) pieces[count++] = {-kInfinity, kInfinity};
        } else {
            double t = -c / (2 * half_b);
            pieces[count++] = half_b > 0 ? Piece{-kInfinity, t} : Piece{t, kInfinity};
        }
    } else {
        double disc = half_b * half_b - a * c;
        if (a > 0) {
            if (disc > 0) {
                double t0, t1;
                quadratic_roots(a, half_b, c, disc, t0, t1);
                pieces[count++] = {t0, t1};
            }
        } else if (disc > 0) {
            double t0, t1;
            quadratic_roots(a, half_b, c, disc, t0, t1);
            pieces[count++] = {-kInfinity, t0};
            pieces[count++] = {t1, kInfinity};
        } else {
            pieces[count++] = {-kInfinity, kInfinity};
        }
    }

    auto side_normal = [&](double t) {
        Vec3 p = o + d * t;
        Vec3 n{p.x, p.y, -(r0 + k * p.z) * k};  // the gradient of f, halved
        // Exactly at an apex the gradient vanishes; the apex lies on a cap, so use the cap's.
        if (n.x == 0 && n.y == 0 && n.z == 0) n = {0, 0, r0 == 0 ? -1.0 : 1.0};
        return n;
    };

    LineInterval r;
    for (int i = 0; i < count; ++i) {
        LineInterval cut;
        // On a tie the cap wins: its normal is defined even where the side meets it at an apex.
        if (pieces[i].lo > slab.t_in) cut.t_in = pieces[i].lo, cut.n_in = side_normal(pieces[i].lo);
        else cut.t_in = slab.t_in, cut.n_in = slab.n_in;
        if (pieces[i].hi < slab.t_out) cut.t_out = pieces[i].hi, cut.n_out = side_normal(pieces[i].hi);
        else cut.t_out = slab.t_out, cut.n_out = slab.n_out;
        if (cut.empty()) continue;
        // Two surviving pieces can only come from rounding at an apex; the solid is convex,
        // so their hull is the answer.
        if (cut.t_in < r.t_in) r.t_in = cut.t_in, r.n_in = cut.n_in;
        if (cut.t_out > r.t_out) r.t_out = cut.t_out, r.n_out = cut.n_out;
    }
    return r;
}

std::vector<LocalCrossing> mesh_crossings(const FlatScene& scene, const kernel::CsgPrimitive& prim,
                                          Vec3 o, Vec3 d) {
    std::vector<LocalCrossing> out;
    uint32_t first = prim.shape.y, count = prim.shape.z;
    for (uint32_t i = first; i < first + count; ++i) {
        const kernel::uvec4& tri = scene.triangles[i];
        TriangleLine tl = triangle_line(xyz(scene.vertices[tri.x]), xyz(scene.vertices[tri.y]),
                                        xyz(scene.vertices[tri.z]), o, d);
        if (tl.parallel) continue;
        // A little beyond inclusive, so rounding cannot lose a crossing through a shared edge
        // between its two triangles. Duplicates and near misses are harmless: the oracle
        // decides mesh membership by point tests and only needs every real crossing listed.
        if (tl.u < -kEdgeSlack || tl.v < -kEdgeSlack || tl.u + tl.v > 1 + kEdgeSlack) continue;
        out.push_back({tl.t, tl.normal, dot(tl.normal, d) < 0});
    }
    return out;
}

std::vector<HalfSpace> convex_half_spaces(const FlatScene& scene, const kernel::CsgPrimitive& prim) {
    std::vector<HalfSpace> planes;
    planes.reserve(prim.shape.y);
    for (uint32_t i = prim.shape.x; i < prim.shape.x + prim.shape.y; ++i)
        planes.push_back({xyz(scene.planes[i]), static_cast<double>(scene.planes[i].w)});
    return planes;
}

PrimitiveLine primitive_line(const FlatScene& scene, uint32_t primitive, Vec3 o, Vec3 d) {
    const kernel::CsgPrimitive& prim = scene.primitives[primitive];
    PrimitiveLine line;
    switch (prim.info.x) {
        case CSG_PRIM_BOX: line.interval = box_interval(o, d); break;
        case CSG_PRIM_SPHERE: line.interval = sphere_interval(o, d); break;
        case CSG_PRIM_CONE:
            line.interval = cone_interval(prim.params.x, prim.params.y, o, d);
            break;
        case CSG_PRIM_CONVEX:
            line.interval = clip_half_spaces(convex_half_spaces(scene, prim), o, d);
            break;
        case CSG_PRIM_MESH:
            line.is_interval = false;
            line.crossings = mesh_crossings(scene, prim, o, d);
            std::sort(line.crossings.begin(), line.crossings.end(),
                      [](const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; });
            return line;
        case CSG_PRIM_TORUS:
            // Not convex: up to four crossings, membership between them by point tests.
            line.is_interval = false;
            line.crossings = torus_crossings(prim.params.x, o, d);
            return line;
        default: break;  // an unknown kind is empty space
    }
    const LineInterval& iv = line.interval;
    if (!iv.empty()) {
        if (std::isfinite(iv.t_in)) line.crossings.push_back({iv.t_in, iv.n_in, true});
        if (std::isfinite(iv.t_out)) line.crossings.push_back({iv.t_out, iv.n_out, false});
    }
    return line;
}

}  // namespace csgray::oracle
