#include "geometry/face_triangulation.h"

#include "geometry/tessellate_2d.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace csgray::geometry {

namespace {

// Up to this many corners a face gets libtess2's own steps; beyond, GLU's sweep covers it.
constexpr size_t kMaxExactCorners = 64;

// libtess2's TESSreal is float; its angle test goes through double sqrt and acos as C promotes.
struct St {
    float s = 0, t = 0;
};

int long_axis(const float v[3]) {
    int i = 0;
    if (std::fabs(v[1]) > std::fabs(v[0])) i = 1;
    if (std::fabs(v[2]) > std::fabs(v[i])) i = 2;
    return i;
}
int short_axis(const float v[3]) {
    int i = 0;
    if (std::fabs(v[1]) < std::fabs(v[0])) i = 1;
    if (std::fabs(v[2]) < std::fabs(v[i])) i = 2;
    return i;
}

// ComputeNormal: the two vertices furthest apart along the widest axis, and the third that makes
// the largest triangle with them (first of equals). "First" is in libtess2's vertex list, where
// tessAddContour puts each new point before the contour's first: points 1, 2, ..., n-1, then 0.
void compute_normal(const std::vector<std::array<float, 3>>& contour, float norm[3]) {
    std::vector<std::array<float, 3>> c(contour.begin() + 1, contour.end());
    c.push_back(contour[0]);
    float min_val[3], max_val[3];
    size_t min_v[3], max_v[3];
    for (int i = 0; i < 3; ++i) min_val[i] = max_val[i] = c[0][i], min_v[i] = max_v[i] = 0;
    for (size_t v = 0; v < c.size(); ++v)
        for (int i = 0; i < 3; ++i) {
            if (c[v][i] < min_val[i]) min_val[i] = c[v][i], min_v[i] = v;
            if (c[v][i] > max_val[i]) max_val[i] = c[v][i], max_v[i] = v;
        }
    int i = 0;
    if (max_val[1] - min_val[1] > max_val[0] - min_val[0]) i = 1;
    if (max_val[2] - min_val[2] > max_val[i] - min_val[i]) i = 2;
    if (min_val[i] >= max_val[i]) {
        norm[0] = 0, norm[1] = 0, norm[2] = 1;
        return;
    }
    const auto& v1 = c[min_v[i]];
    const auto& v2 = c[max_v[i]];
    const float d1[3] = {v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]};
    float max_len2 = 0;
    for (const auto& v : c) {
        const float d2[3] = {v[0] - v2[0], v[1] - v2[1], v[2] - v2[2]};
        const float n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
        const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if (len2 > max_len2) max_len2 = len2, norm[0] = n[0], norm[1] = n[1], norm[2] = n[2];
    }
    if (max_len2 <= 0) {
        norm[0] = norm[1] = norm[2] = 0;
        norm[short_axis(d1)] = 1;
    }
}

// VertLeq: by s, then by t.
bool vert_leq(St u, St v) { return u.s < v.s || (u.s == v.s && u.t <= v.t); }

// calcAngle(v0, v1, v2): the angle at v1.
float calc_angle(St v0, St v1, St v2) {
    const float a[2] = {v2.s - v1.s, v2.t - v1.t};
    const float b[2] = {v0.s - v1.s, v0.t - v1.t};
    float num = a[0] * b[0] + a[1] * b[1];
    const float den = float(std::sqrt(double(a[0] * a[0] + a[1] * a[1])) * std::sqrt(double(b[0] * b[0] + b[1] * b[1])));
    if (den > 0.0f) num /= den;
    if (num < -1.0f) num = -1.0f;
    if (num > 1.0f) num = 1.0f;
    return float(std::acos(double(num)));
}

// tesedgeIsLocallyDelaunay for the edge a-b between the triangles (a, b, c) and (b, a, d).
bool locally_delaunay(St a, St b, St c, St d) {
    return double(calc_angle(a, c, b)) + double(calc_angle(b, d, a)) < M_PI + 0.01;
}

double cross_st(St o, St a, St b) {
    return (double(a.s) - o.s) * (double(b.t) - o.t) - (double(a.t) - o.t) * (double(b.s) - o.s);
}

// tesedgeSign(u, v, w) for u <= v <= w: the sign of v above the line u-w.
float edge_sign(St u, St v, St w) {
    const float gap_l = v.s - u.s, gap_r = w.s - v.s;
    if (gap_l + gap_r > 0) return (v.t - w.t) * gap_l + (v.t - u.t) * gap_r;
    return 0;
}

// tessMeshTessellateMonoRegion on a convex counter-clockwise polygon (one monotone region, as
// libtess2's sweep leaves it). An edge is named by its origin; cutting a triangle off removes its
// middle vertex from the ring.
void monotone_triangles(const std::vector<St>& p, std::vector<std::array<uint32_t, 3>>& tris) {
    const uint32_t n = uint32_t(p.size());
    std::vector<uint32_t> next(n), prev(n);
    for (uint32_t k = 0; k < n; ++k) next[k] = (k + 1) % n, prev[k] = (k + n - 1) % n;
    auto leq = [&](uint32_t a, uint32_t b) { return vert_leq(p[a], p[b]); };
    uint32_t up = 0;
    for (uint32_t guard = 0; leq(next[up], up) && guard < n; ++guard) up = prev[up];
    for (uint32_t guard = 0; leq(up, next[up]) && guard < n; ++guard) up = next[up];
    uint32_t lo = prev[up];
    auto cut_lo = [&] {  // connect(lo->Lnext, lo): the triangle lo.Org, lo.Dst, its next
        const uint32_t x = next[lo], y = next[x];
        tris.push_back({lo, x, y});
        next[lo] = y, prev[y] = lo;
    };
    auto cut_up = [&] {  // connect(up, up->Lprev): the triangle up.Lprev.Org, up.Org, up.Dst
        const uint32_t r = prev[up], q = next[up];
        tris.push_back({r, up, q});
        next[r] = q, prev[q] = r;
        up = r;
    };
    for (uint32_t guard = 0; next[up] != lo && guard < 4 * n; ++guard) {
        if (leq(next[up], lo)) {
            while (next[lo] != up && (leq(next[next[lo]], next[lo]) || edge_sign(p[lo], p[next[lo]], p[next[next[lo]]]) <= 0))
                cut_lo();
            lo = prev[lo];
        } else {
            while (next[lo] != up && (leq(prev[up], up) || edge_sign(p[next[up]], p[up], p[prev[up]]) >= 0)) cut_up();
            up = next[up];
        }
    }
    for (uint32_t guard = 0; next[next[lo]] != up && guard < n; ++guard) cut_lo();
    // What is left is the last triangle.
    tris.push_back({lo, next[lo], next[next[lo]]});
}

// Ear clipping of a counter-clockwise simple polygon (local indices); false if it gets stuck.
bool ear_clip(const std::vector<St>& p, std::vector<std::array<uint32_t, 3>>& tris) {
    std::vector<uint32_t> ring(p.size());
    for (uint32_t k = 0; k < ring.size(); ++k) ring[k] = k;
    size_t guard = 0;
    while (ring.size() > 3) {
        bool cut = false;
        for (size_t k = 0; k < ring.size() && !cut; ++k) {
            const uint32_t a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k], c = ring[(k + 1) % ring.size()];
            if (cross_st(p[a], p[b], p[c]) <= 0) continue;
            bool empty = true;
            for (uint32_t q : ring) {
                if (q == a || q == b || q == c) continue;
                if (cross_st(p[a], p[b], p[q]) >= 0 && cross_st(p[b], p[c], p[q]) >= 0 && cross_st(p[c], p[a], p[q]) >= 0) {
                    empty = false;
                    break;
                }
            }
            if (!empty) continue;
            tris.push_back({a, b, c});
            ring.erase(ring.begin() + long(k));
            cut = true;
        }
        if (!cut || ++guard > p.size() * 2) return false;
    }
    tris.push_back({ring[0], ring[1], ring[2]});
    return true;
}

// libtess2's edge flips until every inner edge is locally Delaunay (bounded, as the predicate is
// not robust).
void refine_delaunay(const std::vector<St>& p, std::vector<std::array<uint32_t, 3>>& tris) {
    const size_t max_flips = tris.size() * tris.size() + 8;
    for (size_t flips = 0; flips < max_flips; ++flips) {
        std::map<std::pair<uint32_t, uint32_t>, std::pair<size_t, int>> directed;  // a->b: triangle, corner of a
        for (size_t t = 0; t < tris.size(); ++t)
            for (int k = 0; k < 3; ++k) directed[{tris[t][k], tris[t][(k + 1) % 3]}] = {t, k};
        bool flipped = false;
        for (const auto& [edge, where] : directed) {
            const auto [a, b] = edge;
            if (a > b) continue;
            auto other = directed.find({b, a});
            if (other == directed.end()) continue;
            const auto& t1 = tris[where.first];
            const auto& t2 = tris[other->second.first];
            const uint32_t c = t1[(where.second + 2) % 3], d = t2[(other->second.second + 2) % 3];
            if (locally_delaunay(p[a], p[b], p[c], p[d])) continue;
            const size_t i1 = where.first, i2 = other->second.first;
            tris[i1] = {a, d, c};
            tris[i2] = {d, b, c};
            flipped = true;
            break;
        }
        if (!flipped) return;
    }
}

}  // namespace

namespace {

void triangulate_contour(const std::vector<Vec3>& vertices, const uint32_t* corners, size_t count,
                         std::vector<std::array<uint32_t, 3>>& out) {
    if (count == 3) {
        out.push_back({corners[0], corners[1], corners[2]});
        return;
    }
    std::vector<std::array<float, 3>> c(count);
    for (size_t k = 0; k < count; ++k) {
        const Vec3& v = vertices[corners[k]];
        c[k] = {float(v.x), float(v.y), float(v.z)};
    }
    float norm[3] = {0, 0, 0};
    compute_normal(c, norm);
    const int i = long_axis(norm);
    const float t_sign = norm[i] > 0 ? 1.0f : -1.0f;
    std::vector<St> p(count);
    for (size_t k = 0; k < count; ++k) p[k] = {c[k][(i + 1) % 3], t_sign * c[k][(i + 2) % 3]};
    // CheckOrientation: the contour's area made non-negative by flipping t.
    float area = 0;
    for (size_t k = 0; k < count; ++k) {
        const St o = p[k], d = p[(k + 1) % count];
        area += (o.s - d.s) * (o.t + d.t);
    }
    if (area < 0)
        for (St& q : p) q.t = -q.t;

    std::vector<std::array<uint32_t, 3>> tris;
    if (count > kMaxExactCorners) {
        // Ear clipping and the flips are quadratic and worse; a long outline (a text or a rounded
        // cap, planar in practice) only needs to be covered: GLU's sweep, in the same projection.
        Polygon2d outline;
        outline.outlines.emplace_back();
        for (const St& q : p) outline.outlines[0].points.push_back({double(q.s), double(q.t)});
        Triangles2d t2;
        bool ok = tessellate_2d(outline, t2).ok && t2.points.size() == count;  // no crossing added points
        for (const auto& t : t2.triangles) ok = ok && cross_st(p[t[0]], p[t[1]], p[t[2]]) >= 0;
        if (ok) {
            for (const auto& t : t2.triangles) out.push_back({corners[t[0]], corners[t[1]], corners[t[2]]});
        } else {
            for (size_t k = 1; k + 1 < count; ++k) out.push_back({corners[0], corners[k], corners[k + 1]});
        }
        return;
    }
    bool convex = true;
    for (size_t k = 0; k < count && convex; ++k) convex = cross_st(p[k], p[(k + 1) % count], p[(k + 2) % count]) > 0;
    if (convex) {
        monotone_triangles(p, tris);
    } else if (!ear_clip(p, tris)) {
        for (size_t k = 1; k + 1 < count; ++k) out.push_back({corners[0], corners[k], corners[k + 1]});
        return;
    }
    refine_delaunay(p, tris);
    for (const auto& t : tris) out.push_back({corners[t[0]], corners[t[1]], corners[t[2]]});
}

}  // namespace
}  // namespace csgray::geometry

namespace csgray::geometry {

void triangulate_face_openscad(const std::vector<Vec3>& vertices, const uint32_t* corners, size_t count,
                               std::vector<std::array<uint32_t, 3>>& out) {
    if (count < 3) return;
    // OpenSCAD's PolySet holds a polyhedron() face reversed (PolySet::insert_vertex puts each point
    // first), and that order is what libtess2 gets: it picks the normal's vertices and the
    // projection's orientation from it.
    std::vector<uint32_t> reversed(corners, corners + count);
    std::reverse(reversed.begin(), reversed.end());
    const size_t first = out.size();
    triangulate_contour(vertices, reversed.data(), count, out);
    for (size_t k = first; k < out.size(); ++k) std::swap(out[k][1], out[k][2]);  // the face's own winding
}

}  // namespace csgray::geometry
