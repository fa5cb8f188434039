#include "core/mesh_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/box_bvh.h"

namespace csgray {

namespace {

// A piece whose box is longer than this many times the median triangle's longest side is cut in
// two at the middle of that side; the extra pieces are at most half the triangle count, so a
// mesh of only long triangles (a fan, a lathe) takes at most 1.5 times the BVH references and
// 2.5 times the triangle slots (core/mesh_bvh.h: each triangle once, then the references).
constexpr double kSplitRatio = 2;

// Every box gets this margin (relative to the mesh's largest coordinate, about one float step
// there) on every side, so a crossing the triangle test accepts lies strictly inside a box of its
// triangle whatever the rounding of the clip points and of the kernel's slab and triangle tests.
// Without it a ray through a vertex on a box's corner (hit by the triangle test, to rounding) can
// miss the box, and a ray along an axis lying in a box face's plane (an orthographic view's)
// gets 0 * 1e30 in csg_box_entry and misses at the max face.
constexpr double kBoxMargin = 0x1p-24;

using Polygon = std::vector<Vec3>;

double component(Vec3 v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

Box polygon_box(const Polygon& p) {
    Box b;
    for (Vec3 v : p) b.expand(v);
    return b;
}

int longest_axis(Vec3 e) { return (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2); }

// Sutherland-Hodgman against the plane x[axis] = c: the part at or below it, and the part at or
// above it.
void split_polygon(const Polygon& p, int axis, double c, Polygon& below, Polygon& above) {
    below.clear();
    above.clear();
    for (size_t i = 0; i < p.size(); ++i) {
        Vec3 a = p[i], b = p[(i + 1) % p.size()];
        double da = component(a, axis) - c, db = component(b, axis) - c;
        if (da <= 0) below.push_back(a);
        if (da >= 0) above.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
            Vec3 x = a + (b - a) * (da / (da - db));
            below.push_back(x);
            above.push_back(x);
        }
    }
}

// The float triangle the tracers test (flatten stores float vertices), in double.
Polygon float_triangle(const TriangleMesh& mesh, const std::array<uint32_t, 3>& tri) {
    Polygon p;
    for (uint32_t v : tri) {
        const Vec3& q = mesh.vertices[v];
        p.push_back({double(float(q.x)), double(float(q.y)), double(float(q.z))});
    }
    return p;
}

}  // namespace

float round_down(double v) {
    float f = float(v);
    return double(f) > v ? std::nextafter(f, -INFINITY) : f;
}

float round_up(double v) {
    float f = float(v);
    return double(f) < v ? std::nextafter(f, INFINITY) : f;
}

std::vector<TriangleReference> mesh_references(const TriangleMesh& mesh) {
    const size_t n = mesh.triangles.size();
    std::vector<TriangleReference> refs(n);
    std::vector<double> sides(n);
    Box all;
    for (size_t i = 0; i < n; ++i) {
        refs[i].triangle = uint32_t(i);
        // The float vertices the tracers test: a box of the double ones can miss a float vertex by
        // its rounding (2^-24 of it), all of the margin below.
        for (const Vec3& q : float_triangle(mesh, mesh.triangles[i])) refs[i].box.expand(q);
        Vec3 e = refs[i].box.extent();
        sides[i] = std::max({e.x, e.y, e.z});
        all = merge(all, refs[i].box);
    }
    const double margin = kBoxMargin * std::max({std::fabs(all.min.x), std::fabs(all.min.y), std::fabs(all.min.z),
                                                 std::fabs(all.max.x), std::fabs(all.max.y), std::fabs(all.max.z)});
    const Vec3 pad{margin, margin, margin};
    if (std::isfinite(margin))
        for (TriangleReference& r : refs) r.box = Box{r.box.min - pad, r.box.max + pad};
    if (n < 2) return refs;
    std::vector<double> sorted = sides;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double limit = kSplitRatio * sorted[n / 2];
    if (!(limit > 0)) return refs;
    // Longest first, so a budget spent early has gone to the triangles that overlap most.
    std::vector<uint32_t> long_ones;
    for (size_t i = 0; i < n; ++i)
        if (sides[i] > limit) long_ones.push_back(uint32_t(i));
    std::stable_sort(long_ones.begin(), long_ones.end(), [&](uint32_t a, uint32_t b) { return sides[a] > sides[b]; });
    size_t budget = n / 2;  // extra pieces left
    std::vector<Polygon> todo;
    Polygon below, above;
    for (size_t k0 = 0; k0 < long_ones.size() && budget > 0; ++k0) {
        const size_t i = long_ones[k0];
        // Halve the longest side until the piece is short enough or the budget is spent.
        std::vector<Polygon> pieces;
        todo.assign(1, float_triangle(mesh, mesh.triangles[i]));
        while (!todo.empty()) {
            Polygon p = std::move(todo.back());
            todo.pop_back();
            Box b = polygon_box(p);
            Vec3 pe = b.extent();
            int axis = longest_axis(pe);
            if (component(pe, axis) <= limit || budget == 0) {
                pieces.push_back(std::move(p));
                continue;
            }
            split_polygon(p, axis, component(b.center(), axis), below, above);
            if (below.size() < 3 || above.size() < 3) {
                pieces.push_back(std::move(p));
                continue;
            }
            budget -= 1;  // one piece becomes two
            todo.push_back(below);
            todo.push_back(above);
        }
        // A piece's box never reaches past the whole triangle's (already padded).
        const Box whole = refs[i].box;
        for (size_t k = 0; k < pieces.size(); ++k) {
            Box b = polygon_box(pieces[k]);
            b = overlap(Box{b.min - pad, b.max + pad}, whole);
            if (k == 0) refs[i].box = b;
            else refs.push_back({uint32_t(i), b});
        }
    }
    return refs;
}

namespace {

struct Pending {
    uint32_t node, begin, end, depth;
};

constexpr int kBins = 16;
// The bin of a centroid c in [lo, lo + extent]: divided first, so that an extent near the
// smallest double cannot make an infinite scale (0 * inf, a NaN bin index).
int bin_of(double c, double lo, double extent) {
    const double f = (c - lo) / extent;
    return f >= 1 ? kBins - 1 : f > 0 ? std::min(kBins - 1, int(f * kBins)) : 0;
}
// Past this depth splits are at the median, whose depth is logarithmic: 32 levels plus
// log2(1.5 * 2^25 / 4), under 24, for the most references --max-triangles allows, stays below the
// tracers' stack (CSG_BVH_STACK, 64), which bounds every BVH's depth.
constexpr uint32_t kSahDepth = 32;

kernel::vec4 lower(Vec3 v) { return {round_down(v.x), round_down(v.y), round_down(v.z), 0}; }
kernel::vec4 upper(Vec3 v) { return {round_up(v.x), round_up(v.y), round_up(v.z), 0}; }

// Binned surface-area heuristic over the reference centroids. On example010 (two surface()
// heightmaps) it opens a quarter fewer boxes per ray than the median split: the median cuts
// through the grid wherever the count says, the SAH where the walls and the bottom's pieces part
// from the grid.
BoxBvh build_sah_bvh(const std::vector<Box>& boxes, uint32_t leaf_size) {
    const size_t n = boxes.size();
    std::vector<Vec3> centroid(n);
    for (size_t i = 0; i < n; ++i) centroid[i] = boxes[i].center();
    BoxBvh bvh;
    bvh.order.resize(n);
    for (size_t i = 0; i < n; ++i) bvh.order[i] = uint32_t(i);
    bvh.nodes.emplace_back();
    std::vector<Pending> todo{{0, 0, uint32_t(n), 0}};
    while (!todo.empty()) {
        Pending p = todo.back();
        todo.pop_back();
        Box box, cbox;
        for (uint32_t i = p.begin; i < p.end; ++i) {
            box = merge(box, boxes[bvh.order[i]]);
            cbox.expand(centroid[bvh.order[i]]);
        }
        bvh.nodes[p.node].box_min = lower(box.min);
        bvh.nodes[p.node].box_max = upper(box.max);
        Vec3 e = cbox.extent();
        if (p.end - p.begin <= leaf_size || std::max({e.x, e.y, e.z}) == 0.0) {
            bvh.nodes[p.node].info = {1u, p.begin, p.end - p.begin, 0u};
            continue;
        }
        uint32_t mid = p.begin;
        if (p.depth < kSahDepth) {
            double best = INFINITY;
            int best_axis = -1, best_bin = 0;
            for (int axis = 0; axis < 3; ++axis) {
                if (!(e[axis] > 0)) continue;
                Box bin_box[kBins];
                uint32_t count[kBins] = {};
                for (uint32_t i = p.begin; i < p.end; ++i) {
                    int b = bin_of(centroid[bvh.order[i]][axis], cbox.min[axis], e[axis]);
                    bin_box[b] = merge(bin_box[b], boxes[bvh.order[i]]);
                    ++count[b];
                }
                double right_area[kBins];
                uint32_t right_count[kBins];
                Box acc;
                uint32_t c = 0;
                for (int b = kBins - 1; b > 0; --b) {
                    acc = merge(acc, bin_box[b]);
                    c += count[b];
                    right_area[b] = acc.surface_area();
                    right_count[b] = c;
                }
                acc = Box{};
                c = 0;
                for (int b = 0; b + 1 < kBins; ++b) {
                    acc = merge(acc, bin_box[b]);
                    c += count[b];
                    if (c == 0 || right_count[b + 1] == 0) continue;
                    double cost = acc.surface_area() * c + right_area[b + 1] * right_count[b + 1];
                    if (cost < best) best = cost, best_axis = axis, best_bin = b;
                }
            }
            if (best_axis >= 0) {
                auto split = std::partition(bvh.order.begin() + p.begin, bvh.order.begin() + p.end, [&](uint32_t r) {
                    return bin_of(centroid[r][best_axis], cbox.min[best_axis], e[best_axis]) <= best_bin;
                });
                mid = uint32_t(split - bvh.order.begin());
            }
        }
        if (mid == p.begin || mid == p.end) {
            int axis = (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2);
            mid = p.begin + (p.end - p.begin) / 2;
            std::nth_element(bvh.order.begin() + p.begin, bvh.order.begin() + mid, bvh.order.begin() + p.end,
                             [&](uint32_t a, uint32_t b) { return centroid[a][axis] < centroid[b][axis]; });
        }
        uint32_t left = uint32_t(bvh.nodes.size());
        bvh.nodes[p.node].info = {0u, left, left + 1, 0u};
        bvh.nodes.emplace_back();
        bvh.nodes.emplace_back();
        todo.push_back({left, p.begin, mid, p.depth + 1});
        todo.push_back({left + 1, mid, p.end, p.depth + 1});
    }
    return bvh;
}

}  // namespace

MeshBvh build_mesh_bvh(const TriangleMesh& mesh) {
    std::vector<TriangleReference> refs = mesh_references(mesh);
    std::vector<Box> boxes(refs.size());
    for (size_t i = 0; i < refs.size(); ++i) boxes[i] = refs[i].box;
    BoxBvh b = build_sah_bvh(boxes, 4);
    MeshBvh out;
    out.nodes = std::move(b.nodes);
    const size_t n = mesh.triangles.size();
    if (refs.size() == n) {
        out.triangle_order = std::move(b.order);
        return out;
    }
    out.triangle_order.reserve(n + refs.size());
    for (size_t i = 0; i < n; ++i) out.triangle_order.push_back(uint32_t(i));
    for (uint32_t r : b.order) out.triangle_order.push_back(refs[r].triangle);
    for (kernel::CsgBvhNode& node : out.nodes)
        if (node.info.x == 1u) node.info.y += uint32_t(n);
    return out;
}

}  // namespace csgray
