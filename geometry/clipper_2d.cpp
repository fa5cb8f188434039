#include "geometry/clipper_2d.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <unordered_map>

#include "geometry/openscad_facets.h"
#include "geometry/shapes_2d.h"

namespace csgray::geometry {

namespace {

namespace cl = ClipperLib;

bool representable(double v) { return std::isfinite(v) && std::fabs(v * kClipperScale) < kClipperMaxScaled; }

void warn(Diagnostics* warnings, const std::string& message) {
    if (warnings) warnings->push_back(Diagnostic::warning({}, message));
}

// OpenSCAD's fromOutline2d: the scaled point truncated toward zero (the double -> cInt
// conversion of IntPoint's constructor); unsanitized outlines turned counter-clockwise, because
// OpenSCAD unions them even-odd afterwards and a clockwise one would otherwise cancel.
cl::Paths to_paths(const Polygon2d& polygon, Diagnostics* warnings) {
    cl::Paths paths;
    paths.reserve(polygon.outlines.size());
    for (const Outline2d& o : polygon.outlines) {
        if (!std::all_of(o.points.begin(), o.points.end(), [](Vec2 v) { return representable(v.x) && representable(v.y); })) {
            warn(warnings, "Range check failed for polygon. skipping");
            continue;
        }
        cl::Path p;
        p.reserve(o.points.size());
        for (const Vec2& v : o.points) p.emplace_back(cl::cInt(v.x * kClipperScale), cl::cInt(v.y * kClipperScale));
        if (!polygon.sanitized && !cl::Orientation(p)) std::reverse(p.begin(), p.end());
        paths.push_back(std::move(p));
    }
    return paths;
}

// OpenSCAD's toPolygon2d: the tree walked depth first, each contour cleaned (points closer than
// ~1.415 grid units to a neighbour or collinear dropped) and kept when 3 points remain.
Polygon2d to_polygon(const cl::PolyTree& tree) {
    Polygon2d out;
    out.sanitized = true;
    for (const cl::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
        cl::Path cleaned;
        cl::CleanPolygon(node->Contour, cleaned);
        if (cleaned.size() < 3) continue;
        Outline2d o;
        o.points.reserve(cleaned.size());
        for (const cl::IntPoint& ip : cleaned) o.points.push_back({1.0 * ip.X / kClipperScale, 1.0 * ip.Y / kClipperScale});
        out.outlines.push_back(std::move(o));
    }
    return out;
}

cl::PolyTree sanitize_paths(const cl::Paths& paths) {
    cl::PolyTree result;
    cl::Clipper clipper;
    clipper.AddPaths(paths, cl::ptSubject, true);
    clipper.Execute(cl::ctUnion, result, cl::pftEvenOdd);
    return result;
}

// The paths of one boolean operand: sanitized first unless the polygon already is.
cl::Paths operand_paths(const Polygon2d& polygon, Diagnostics* warnings) {
    cl::Paths paths = to_paths(polygon, warnings);
    if (!polygon.sanitized) cl::PolyTreeToPaths(sanitize_paths(paths), paths);
    return paths;
}

cl::ClipType clip_type(BooleanOp op) {
    switch (op) {
        case BooleanOp::Union: return cl::ctUnion;
        case BooleanOp::Difference: return cl::ctDifference;
        case BooleanOp::Intersection: return cl::ctIntersection;
    }
    return cl::ctUnion;
}

Polygon2d run_boolean(const std::vector<cl::Paths>& operands, cl::ClipType type) {
    cl::Clipper clipper;
    cl::PolyTree result;
    if (type == cl::ctIntersection && operands.size() >= 2) {
        cl::Paths source = operands[0];
        for (size_t i = 1; i < operands.size(); ++i) {
            clipper.AddPaths(source, cl::ptSubject, true);
            clipper.AddPaths(operands[i], cl::ptClip, true);
            clipper.Execute(type, result, cl::pftNonZero, cl::pftNonZero);
            if (i + 1 != operands.size()) {
                cl::PolyTreeToPaths(result, source);
                clipper.Clear();
            }
        }
        return to_polygon(result);
    }
    for (size_t i = 0; i < operands.size(); ++i) clipper.AddPaths(operands[i], i == 0 ? cl::ptSubject : cl::ptClip, true);
    clipper.Execute(type, result, cl::pftNonZero, cl::pftNonZero);
    return to_polygon(result);
}

// OpenSCAD's minkowski_outline: Clipper's MinkowskiSum quads without its final union (OpenSCAD
// avoids it for robustness), every quad turned counter-clockwise.
void convolve(const cl::Path& poly, const cl::Path& path, cl::Paths& quads) {
    const size_t n_poly = poly.size(), n_path = path.size();
    if (n_poly == 0 || n_path == 0) return;
    std::vector<cl::Path> moved(n_path);
    for (size_t i = 0; i < n_path; ++i) {
        moved[i].reserve(n_poly);
        for (const cl::IntPoint& q : poly) moved[i].emplace_back(path[i].X + q.X, path[i].Y + q.Y);
    }
    for (size_t i = 0; i < n_path; ++i)
        for (size_t j = 0; j < n_poly; ++j) {
            cl::Path quad{moved[i][j], moved[(i + 1) % n_path][j], moved[(i + 1) % n_path][(j + 1) % n_poly],
                          moved[i][(j + 1) % n_poly]};
            if (!cl::Orientation(quad)) cl::ReversePath(quad);
            quads.push_back(std::move(quad));
        }
}

// OpenSCAD's fill_minkowski_insides: `a` translated to the first point of each counter-clockwise
// path of `b`, which covers the inside the convolution's quads leave open.
void fill_insides(const cl::Paths& a, const cl::Paths& b, cl::Paths& target) {
    for (const cl::Path& b_path : b) {
        if (b_path.empty() || !cl::Orientation(b_path)) continue;
        const cl::IntPoint delta = b_path[0];
        for (const cl::Path& path : a) {
            target.push_back(path);
            for (cl::IntPoint& p : target.back()) {
                p.X += delta.X;
                p.Y += delta.Y;
            }
        }
    }
}

cl::JoinType join_type(OffsetJoin join) {
    switch (join) {
        case OffsetJoin::Round: return cl::jtRound;
        case OffsetJoin::Miter: return cl::jtMiter;
        case OffsetJoin::Square: return cl::jtSquare;
    }
    return cl::jtRound;
}

// Clipper reports failures by exceptions; none may escape into callers (bad_alloc included).
template <typename F>
Polygon2d guarded(Diagnostics* warnings, F&& f) {
    try {
        return f();
    } catch (const std::exception& e) {
        warn(warnings, std::string("Clipper failed: ") + e.what());
    } catch (...) {
        warn(warnings, "Clipper failed");
    }
    Polygon2d empty;
    empty.sanitized = true;
    return empty;
}

}  // namespace

Polygon2d sanitize_2d(const Polygon2d& polygon, Diagnostics* warnings) {
    return guarded(warnings, [&] { return to_polygon(sanitize_paths(to_paths(polygon, warnings))); });
}

Polygon2d boolean_2d(BooleanOp op, const std::vector<Polygon2d>& children, Diagnostics* warnings) {
    if (children.empty()) return Polygon2d{};
    if (children.size() == 1) return children[0];
    return guarded(warnings, [&] {
        std::vector<cl::Paths> operands;
        operands.reserve(children.size());
        for (const Polygon2d& child : children) operands.push_back(operand_paths(child, warnings));
        return run_boolean(operands, clip_type(op));
    });
}

void restore_exact_points(Polygon2d& result, const std::vector<Polygon2d>& inputs) {
    struct Exact {
        Vec2 point;
        bool shared = false;
    };
    std::unordered_map<uint64_t, Exact> exact;
    // The grid point as to_paths makes it; the key packs both coordinates (collisions between
    // different points only cost a restored point, never a wrong one: the point is compared).
    auto key = [](cl::cInt x, cl::cInt y) { return uint64_t(x) * 0x9E3779B97F4A7C15ull ^ uint64_t(y); };
    struct Grid {
        cl::cInt x, y;
    };
    auto grid = [](Vec2 v) { return Grid{cl::cInt(v.x * kClipperScale), cl::cInt(v.y * kClipperScale)}; };
    for (const Polygon2d& p : inputs)
        for (const Outline2d& o : p.outlines)
            for (const Vec2& v : o.points) {
                if (!representable(v.x) || !representable(v.y)) continue;
                const Grid g = grid(v);
                auto [it, fresh] = exact.try_emplace(key(g.x, g.y), Exact{v, false});
                if (!fresh && (it->second.point.x != v.x || it->second.point.y != v.y)) it->second.shared = true;
            }
    for (Outline2d& o : result.outlines)
        for (Vec2& v : o.points) {
            // A result point is an integer over the scale, exactly.
            const cl::cInt x = cl::cInt(std::llround(v.x * kClipperScale)), y = cl::cInt(std::llround(v.y * kClipperScale));
            const auto it = exact.find(key(x, y));
            if (it == exact.end() || it->second.shared) continue;
            const Grid g = grid(it->second.point);
            if (g.x == x && g.y == y) v = it->second.point;
        }
}

double offset_arc_tolerance(double delta, double fn, double fs, double fa) {
    const double n = openscad_fragments(std::fabs(delta), fn, fs, fa);
    return std::fabs(delta) * (1 - openscad_cos_degrees(180 / n));
}

Polygon2d offset_2d(const Polygon2d& polygon, double delta, OffsetJoin join, double miter_limit, double arc_tolerance,
                    Diagnostics* warnings) {
    if (!std::isfinite(delta) || !representable(delta)) {
        warn(warnings, "offset: delta is not a finite number within Clipper's range");
        return Polygon2d{};
    }
    return guarded(warnings, [&] {
        cl::ClipperOffset co(miter_limit, arc_tolerance * kClipperScale);
        co.AddPaths(to_paths(polygon, warnings), join_type(join), cl::etClosedPolygon);
        cl::PolyTree result;
        co.Execute(result, delta * kClipperScale);
        return to_polygon(result);
    });
}

Polygon2d hull_2d(const std::vector<Polygon2d>& children) {
    std::vector<Vec2> points;
    for (const Polygon2d& c : children)
        for (const Outline2d& o : c.outlines) points.insert(points.end(), o.points.begin(), o.points.end());
    Polygon2d out;
    if (points.empty()) return out;
    std::sort(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    points.erase(std::unique(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }),
                 points.end());
    // CGAL's orientationC2 with doubles: the sign of (q - p) x (r - p).
    auto left_turn = [](Vec2 p, Vec2 q, Vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x) > 0; };
    // Andrew's monotone chain: the lower hull left to right, then the upper right to left, which
    // starts the counter-clockwise loop at the lexicographically smallest point as CGAL does.
    std::vector<Vec2> hull;
    hull.reserve(points.size() + 1);
    for (int pass = 0; pass < 2; ++pass) {
        const size_t floor = hull.size();
        for (size_t k = 0; k < points.size(); ++k) {
            const Vec2 p = pass == 0 ? points[k] : points[points.size() - 1 - k];
            while (hull.size() >= floor + 2 && !left_turn(hull[hull.size() - 2], hull.back(), p)) hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();  // the chain's last point starts the other chain
    }
    if (hull.empty()) hull.push_back(points[0]);  // a single point
    out.outlines.push_back(Outline2d{std::move(hull)});
    return out;
}

Polygon2d minkowski_2d(const std::vector<Polygon2d>& children, Diagnostics* warnings) {
    if (children.empty()) return Polygon2d{};
    if (children.size() == 1) return children[0];
    return guarded(warnings, [&] {
        cl::Paths lhs = to_paths(children[0], warnings);
        cl::Paths terms;  // the last child's terms, unioned at the end
        for (size_t i = 1; i < children.size(); ++i) {
            if (children[i].empty()) continue;
            const cl::Paths rhs = to_paths(children[i], warnings);
            terms.clear();
            for (const cl::Path& rhs_path : rhs)
                for (const cl::Path& lhs_path : lhs) convolve(lhs_path, rhs_path, terms);
            fill_insides(lhs, rhs, terms);
            fill_insides(rhs, lhs, terms);
            if (i + 1 != children.size()) {
                cl::Clipper c;
                c.AddPaths(terms, cl::ptSubject, true);
                c.Execute(cl::ctUnion, lhs, cl::pftNonZero, cl::pftNonZero);
            }
        }
        cl::Clipper c;
        c.AddPaths(terms, cl::ptSubject, true);
        cl::PolyTree tree;
        c.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
        return to_polygon(tree);
    });
}

double signed_area_2d(const Polygon2d& polygon) {
    double area = 0;
    for (const Outline2d& o : polygon.outlines) {
        const size_t n = o.points.size();
        for (size_t i = 0; i < n; ++i) {
            const Vec2 a = o.points[i], b = o.points[(i + 1) % n];
            area += a.x * b.y - b.x * a.y;
        }
    }
    return area / 2;
}

}  // namespace csgray::geometry
