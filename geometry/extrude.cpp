#include "geometry/extrude.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "geometry/openscad_facets.h"
#include "geometry/shapes_2d.h"
#include "geometry/tessellate_2d.h"

namespace csgray::geometry {

namespace {

constexpr double kGridFine = 0.00000095367431640625;  // OpenSCAD's GRID_FINE, 2^-20
constexpr double kDegToRad = 0.017453292519943295769;
constexpr double kMaxCount = 2147483647.0;

// A count OpenSCAD computes in double and casts to int, saturated instead of overflowing.
int to_count(double v) { return std::isnan(v) ? 1 : int(std::fmin(std::fmax(v, -kMaxCount), kMaxCount)); }

// Calc::get_helix_slices: the twist cut into $fn-per-turn, or the fewer of $fa steps and $fs
// steps along the helix, at least 3 per full turn.
int helix_slices(double r_sqr, double height, double twist, double fn, double fs, double fa) {
    twist = std::fabs(twist);
    const int min_slices = std::max(to_count(std::ceil(twist / 120.0)), 1);
    if (std::sqrt(r_sqr) < kGridFine || std::isinf(fn) || std::isnan(fn)) return min_slices;
    if (fn > 0.0) return std::max(to_count(std::ceil(twist / 360.0 * fn)), min_slices);
    const double t = twist * kDegToRad, c = height / t;
    const int fa_slices = to_count(std::ceil(twist / fa));
    const int fs_slices = to_count(std::ceil(t * std::sqrt(r_sqr + c * c) / fs));
    return std::max(std::min(fa_slices, fs_slices), min_slices);
}

double archimedes_length(double a, double theta) {
    return 0.5 * a * (theta * std::sqrt(1 + theta * theta) + std::asinh(theta));
}

// Calc::get_conical_helix_slices: as helix_slices, $fs along the spiral the scaled twist makes.
int conical_helix_slices(double r_sqr, double height, double twist, double scale, double fn, double fs, double fa) {
    twist = std::fabs(twist);
    const double r = std::sqrt(r_sqr);
    const int min_slices = std::max(to_count(std::ceil(twist / 120.0)), 1);
    if (r < kGridFine || std::isinf(fn) || std::isnan(fn)) return min_slices;
    if (fn > 0.0) return std::max(to_count(std::ceil(twist * fn / 360)), min_slices);
    const double rads = twist * kDegToRad;
    const double angle_end = scale > 1 ? rads * scale / (scale - 1) : rads / (1 - scale);
    const double angle_start = angle_end - rads;
    const double a = r / angle_end;
    const double spiral = archimedes_length(a, angle_end) - archimedes_length(a, angle_start);
    const double total = std::sqrt(spiral * spiral + height * height);
    const int fs_slices = to_count(std::ceil(total / fs));
    const int fa_slices = to_count(std::ceil(twist / fa));
    return std::max(std::min(fa_slices, fs_slices), min_slices);
}

// Calc::get_diagonal_slices: $fn itself, or $fs steps along the longest path a point takes.
int diagonal_slices(double delta_sqr, double height, double fn, double fs) {
    if (std::sqrt(delta_sqr) < kGridFine || std::isinf(fn) || std::isnan(fn)) return 1;
    if (fn > 0.0) return std::max(to_count(fn), 1);
    return std::max(to_count(std::ceil(std::sqrt(delta_sqr + height * height) / fs)), 1);
}

// Points welded by exact value (-0 and +0 alike), triangles with a repeated corner dropped.
class Welder {
public:
    explicit Welder(TriangleMesh& mesh) : mesh_(mesh) {}
    uint32_t vertex(Vec3 p) {
        Key k{bits(p.x), bits(p.y), bits(p.z)};
        auto [it, inserted] = index_.try_emplace(k, uint32_t(mesh_.vertices.size()));
        if (inserted) mesh_.vertices.push_back(p);
        return it->second;
    }
    void triangle(Vec3 a, Vec3 b, Vec3 c) {
        const uint32_t i = vertex(a), j = vertex(b), k = vertex(c);
        if (i != j && j != k && i != k) mesh_.triangles.push_back({i, j, k});
    }

private:
    struct Key {
        uint64_t x, y, z;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        size_t operator()(const Key& k) const {
            uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
            h ^= k.y + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
            h ^= k.z + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
            return size_t(h);
        }
    };
    static uint64_t bits(double v) {
        if (v == 0) v = 0;  // -0 is +0
        uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        return b;
    }
    TriangleMesh& mesh_;
    std::unordered_map<Key, uint32_t, Hash> index_;
};

// Eigen's Scaling(scale) * Affine2d(rotate_degrees(-rot)) applied to v, product for product.
struct Turn {
    double m00, m01, m10, m11;
    Turn(double rot, Vec2 scale) {
        const double s = openscad_sin_degrees(-rot), c = openscad_cos_degrees(-rot);
        m00 = scale.x * c;
        m01 = scale.x * -s;
        m10 = scale.y * s;
        m11 = scale.y * c;
    }
    Vec2 operator()(Vec2 v) const { return {m00 * v.x + m01 * v.y, m10 * v.x + m11 * v.y}; }
};

bool same(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

// OpenSCAD's sgn_vdiff: the lengths compared to 10 ppm of their mean.
int sgn_vdiff(Vec2 v1, Vec2 v2) {
    const double l1 = std::hypot(v1.x, v1.y), l2 = std::hypot(v2.x, v2.y);
    return 2 * std::fabs(l1 - l2) * 1e5 > l1 + l2 ? (l1 < l2 ? -1 : 1) : 0;
}

bool finite_points(const Polygon2d& p) {
    for (const Outline2d& o : p.outlines)
        for (const Vec2& v : o.points)
            if (!std::isfinite(v.x) || !std::isfinite(v.y)) return false;
    return true;
}

uint64_t point_count(const Polygon2d& p) {
    uint64_t n = 0;
    for (const Outline2d& o : p.outlines) n += o.points.size();
    return n;
}

// OpenSCAD's caps come from the polygon's tessellation: the caller maps each 2D point to 3D and
// says whether to reverse the triangles.
template <typename Map>
void add_cap(Welder& w, const Triangles2d& cap, bool reverse, Map&& to_3d) {
    for (const auto& t : cap.triangles) {
        const Vec3 a = to_3d(cap.points[t[0]]), b = to_3d(cap.points[t[1]]), c = to_3d(cap.points[t[2]]);
        if (reverse)
            w.triangle(c, b, a);
        else
            w.triangle(a, b, c);
    }
}

// OpenSCAD extrudes what it is given: sanitized outlines in all but a hull's case, whose single
// outline it takes as it stands. Outlines under 3 points (a degenerate hull) bound nothing.
Status prepare(const Polygon2d& in, Polygon2d& poly) {
    if (!finite_points(in)) return Status::error({}, "a 2D point is not finite");
    poly = in;
    std::erase_if(poly.outlines, [](const Outline2d& o) { return o.points.size() < 3; });
    return Status::success();
}

}  // namespace

int linear_extrude_slices(const Polygon2d& polygon, const LinearExtrude& p) {
    if (p.slices > 0) return p.slices;
    const double sx = std::max(p.scale.x, 0.0), sy = std::max(p.scale.y, 0.0);
    if (p.twist != 0) {
        double max_r1_sqr = 0;
        for (const Outline2d& o : polygon.outlines)
            for (const Vec2& v : o.points) max_r1_sqr = std::fmax(max_r1_sqr, v.x * v.x + v.y * v.y);
        if ((sx == 1.0 && sy == 1.0) || sx != sy) return helix_slices(max_r1_sqr, p.height, p.twist, p.fn, p.fs, p.fa);
        return conical_helix_slices(max_r1_sqr, p.height, p.twist, sx, p.fn, p.fs, p.fa);
    }
    if (sx != sy) {
        double max_delta_sqr = 0;
        for (const Outline2d& o : polygon.outlines)
            for (const Vec2& v : o.points) {
                const double dx = v.x - v.x * sx, dy = v.y - v.y * sy;
                max_delta_sqr = std::fmax(max_delta_sqr, dx * dx + dy * dy);
            }
        return diagonal_slices(max_delta_sqr, p.height, p.fn, p.fs);
    }
    return 1;
}

Status linear_extrude_mesh(const Polygon2d& input, const LinearExtrude& p, TriangleMesh& out) {
    out = TriangleMesh{};
    if (!std::isfinite(p.height) || !std::isfinite(p.twist) || !std::isfinite(p.scale.x) || !std::isfinite(p.scale.y))
        return Status::error({}, "linear_extrude: height, twist and scale must be finite numbers");
    if (p.height <= 0 || input.empty()) return Status::success();
    Polygon2d poly;
    if (Status st = prepare(input, poly); !st.ok) return Status::error({}, "linear_extrude: " + st.message);
    if (poly.empty()) return Status::success();

    const double sx = std::max(p.scale.x, 0.0), sy = std::max(p.scale.y, 0.0);
    const double h1 = p.center ? -p.height / 2.0 : 0, h2 = p.center ? p.height / 2.0 : p.height;
    const int slices_int = linear_extrude_slices(poly, p);
    const uint64_t slices = uint64_t(std::max(slices_int, 1));
    const uint64_t points = point_count(poly);
    if (Status st = check_mesh_triangles(p.limits, 2 * points * slices + 2 * points, {}); !st.ok) return st;

    Triangles2d cap;
    if (Status st = tessellate_2d(poly, cap, p.limits.mesh_triangles); !st.ok)
        return Status::error({}, "linear_extrude: " + st.message);

    Welder w(out);
    // Ring j (0..slices): the outline turned by twist j / slices, scaled, at its height, each
    // term computed as OpenSCAD's slice loop computes it, so neighbouring slices share rings.
    auto turn_at = [&](uint64_t j) {
        return Turn(p.twist * double(j) / double(slices),
                    {1 - (1 - sx) * double(j) / double(slices), 1 - (1 - sy) * double(j) / double(slices)});
    };
    auto height_at = [&](uint64_t j) { return h1 + (h2 - h1) * double(j) / double(slices); };

    add_cap(w, cap, true, [&](Vec2 v) { return Vec3{v.x, v.y, h1}; });  // the bottom, its own points
    if (sx > 0 && sy > 0) {
        const Turn top = turn_at(slices);
        add_cap(w, cap, false, [&](Vec2 v) {
            const Vec2 q = top(v);
            return Vec3{q.x, q.y, h2};
        });
    }

    for (uint64_t j = 0; j < slices; ++j) {
        const double rot1 = p.twist * double(j) / double(slices), rot2 = p.twist * double(j + 1) / double(slices);
        const Turn t1 = turn_at(j), t2 = turn_at(j + 1);
        const double z1 = height_at(j), z2 = height_at(j + 1);
        const Vec2 scale2{1 - (1 - sx) * double(j + 1) / double(slices), 1 - (1 - sy) * double(j + 1) / double(slices)};
        const bool any_zero = scale2.x == 0 || scale2.y == 0;
        const bool any_non_zero = scale2.x != 0 || scale2.y != 0;
        const bool back_twist = rot2 <= rot1;
        for (const Outline2d& o : poly.outlines) {
            const size_t n = o.points.size();
            double area2 = 0;  // OpenSCAD's `positive`: Clipper's orientation of the outline
            for (size_t i = 0; i < n; ++i) {
                const Vec2 a = o.points[i], b = o.points[(i + 1) % n];
                area2 += a.x * b.y - b.x * a.y;
            }
            const bool positive = !poly.sanitized || area2 >= 0;  // unsanitized outlines count as positive
            const bool flip = !positive != back_twist;
            Vec2 prev1 = t1(o.points[0]), prev2 = t2(o.points[0]);
            for (size_t i = 1; i <= n; ++i) {
                const Vec2 curr1 = t1(o.points[i % n]), curr2 = t2(o.points[i % n]);
                const int diff = sgn_vdiff({prev1.x - curr2.x, prev1.y - curr2.y}, {curr1.x - prev2.x, curr1.y - prev2.y});
                const bool split_first = diff == -1 || (diff == 0 && !flip);
                const Vec3 p1{prev1.x, prev1.y, z1}, c1{curr1.x, curr1.y, z1};
                const Vec3 p2{prev2.x, prev2.y, z2}, c2{curr2.x, curr2.y, z2};
                const bool second = !any_zero || (any_non_zero && !same(prev2, curr2));
                // OpenSCAD inserts each corner at the front of its polygon: its triangles are
                // the reverse of the order its code lists them in.
                if (split_first != any_zero) {
                    w.triangle(c1, c2, p1);
                    if (second) w.triangle(p2, p1, c2);
                } else {
                    w.triangle(c1, p2, p1);
                    if (second) w.triangle(c1, c2, p2);
                }
                prev1 = curr1;
                prev2 = curr2;
            }
        }
    }
    return Status::success();
}

int rotate_extrude_fragments(const Polygon2d& polygon, const RotateExtrude& params) {
    double min_x = 0, max_x = 0;
    for (const Outline2d& o : polygon.outlines)
        for (const Vec2& v : o.points) {
            min_x = std::fmin(min_x, v.x);
            max_x = std::fmax(max_x, v.x);
        }
    double angle = params.angle;
    if (angle <= -360 || angle > 360) angle = 360;
    const double f = double(openscad_fragments(max_x - min_x, params.fn, params.fs, params.fa)) * std::fabs(angle) / 360;
    return to_count(std::fmax(f, 1));
}

Status rotate_extrude_mesh(const Polygon2d& input, const RotateExtrude& params, TriangleMesh& out) {
    out = TriangleMesh{};
    if (std::isnan(params.angle)) return Status::error({}, "rotate_extrude: angle is not a number");
    double angle = params.angle;
    if (angle <= -360 || angle > 360) angle = 360;
    if (angle == 0 || input.empty()) return Status::success();
    Polygon2d poly;
    if (Status st = prepare(input, poly); !st.ok) return Status::error({}, "rotate_extrude: " + st.message);
    if (poly.empty()) return Status::success();

    double min_x = 0, max_x = 0;
    for (const Outline2d& o : poly.outlines)
        for (const Vec2& v : o.points) {
            min_x = std::fmin(min_x, v.x);
            max_x = std::fmax(max_x, v.x);
            if ((max_x - min_x) > max_x && (max_x - min_x) > std::fabs(min_x)) {
                char text[160];
                std::snprintf(text, sizeof text,
                              "all points for rotate_extrude() must have the same X coordinate sign (range is %.2f -> %.2f)",
                              min_x, max_x);
                return Status::error({}, text);
            }
        }
    RotateExtrude clamped = params;
    clamped.angle = angle;
    const uint64_t fragments = uint64_t(rotate_extrude_fragments(poly, clamped));
    const uint64_t points = point_count(poly);
    if (Status st = check_mesh_triangles(params.limits, 2 * points * fragments + 2 * points, {}); !st.ok) return st;

    const bool full = angle == 360;
    const bool flip_faces = (min_x >= 0 && angle > 0 && !full) || (min_x < 0 && (angle < 0 || full));
    // Ring j's angle (j = 0..fragments) in OpenSCAD's degrees: sin gives x, cos gives y.
    auto ring_angle = [&](uint64_t j) {
        if (full) return -90 + double(j % fragments) * 360.0 / double(fragments);
        return j == 0 ? 90.0 : 90 - double(j) * angle / double(fragments);
    };
    auto on_ring = [](Vec2 v, double s, double c) { return Vec3{v.x * s, v.x * c, v.y}; };

    Welder w(out);
    if (!full) {
        Triangles2d cap;
        if (Status st = tessellate_2d(poly, cap, params.limits.mesh_triangles); !st.ok)
            return Status::error({}, "rotate_extrude: " + st.message);
        // The start cap is OpenSCAD's rotation by 90 degrees about x, which puts (x, y) at
        // (x, 0, y) exactly as ring 0 does; the end cap is put on the last ring's points.
        const double s0 = openscad_sin_degrees(ring_angle(0)), c0 = openscad_cos_degrees(ring_angle(0));
        add_cap(w, cap, !flip_faces, [&](Vec2 v) { return on_ring(v, s0, c0); });
        const double s1 = openscad_sin_degrees(ring_angle(fragments)), c1 = openscad_cos_degrees(ring_angle(fragments));
        add_cap(w, cap, flip_faces, [&](Vec2 v) { return on_ring(v, s1, c1); });
    }

    std::vector<Vec3> rings[2];
    for (const Outline2d& o : poly.outlines) {
        const size_t n = o.points.size();
        auto fill = [&](std::vector<Vec3>& ring, double a) {
            const double s = openscad_sin_degrees(a), c = openscad_cos_degrees(a);
            ring.resize(n);
            for (size_t i = 0; i < n; ++i) ring[i] = on_ring(o.points[flip_faces ? n - 1 - i : i], s, c);
        };
        fill(rings[0], ring_angle(0));
        for (uint64_t j = 0; j < fragments; ++j) {
            fill(rings[(j + 1) % 2], ring_angle(j + 1));
            const std::vector<Vec3>& r0 = rings[j % 2];
            const std::vector<Vec3>& r1 = rings[(j + 1) % 2];
            for (size_t i = 0; i < n; ++i) {
                const size_t k = (i + 1) % n;
                // Reversed from OpenSCAD's listing, which inserts each corner at the front.
                w.triangle(r0[k], r1[k], r0[i]);
                w.triangle(r1[k], r1[i], r0[i]);
            }
        }
    }
    return Status::success();
}

double signed_volume(const TriangleMesh& mesh) {
    double v = 0;
    for (const auto& t : mesh.triangles) v += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
    return v / 6;
}

}  // namespace csgray::geometry
