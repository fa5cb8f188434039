#include "core/convex_faces.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <numeric>

namespace csgray {

namespace {

constexpr double kRelativeTolerance = 4e-6;  // geometry/polyhedron.cpp's kPlaneTolerance

// Merges vertices closer than `tol` (planes meeting in one corner give it several times),
// keeping the first of each in input order.
std::vector<Vec3> distinct(const std::vector<Vec3>& in, double tol) {
    std::vector<uint32_t> order(in.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return in[a].x < in[b].x; });
    std::vector<uint32_t> keeper(in.size());
    std::iota(keeper.begin(), keeper.end(), 0u);
    for (size_t i = 0; i < order.size(); ++i) {
        const uint32_t a = order[i];
        if (keeper[a] != a) continue;
        for (size_t j = i + 1; j < order.size() && in[order[j]].x - in[a].x <= tol; ++j) {
            const uint32_t b = order[j];
            if (keeper[b] == b && length(in[b] - in[a]) <= tol) keeper[b] = std::min(a, keeper[b]) == a ? a : keeper[b];
        }
    }
    std::vector<Vec3> out;
    for (uint32_t i = 0; i < in.size(); ++i)
        if (keeper[i] == i) out.push_back(in[i]);
    return out;
}

// The points in a box tree, so finding the corners on each of a polyhedron's planes costs a few
// boxes per plane rather than a pass over every corner (a sphere of 2,000 facets has 2,000 of
// each; the flat layout rebuilds faces of every many-planed polyhedron it traces as a mesh).
class PointTree {
public:
    explicit PointTree(const std::vector<Vec3>& points) : points_(points), order_(points.size()) {
        std::iota(order_.begin(), order_.end(), 0u);
        if (!points.empty()) build(0, uint32_t(points.size()));
    }
    // Appends every point within `tol` of the plane.
    void near_plane(const Plane& pl, double tol, std::vector<uint32_t>& out) const {
        if (nodes_.empty()) return;
        std::vector<uint32_t> stack{0};
        while (!stack.empty()) {
            const Node& n = nodes_[stack.back()];
            stack.pop_back();
            // The box's extent along the normal: its corners' extreme projections.
            const Vec3 hi{pl.normal.x >= 0 ? n.box.max.x : n.box.min.x, pl.normal.y >= 0 ? n.box.max.y : n.box.min.y,
                          pl.normal.z >= 0 ? n.box.max.z : n.box.min.z};
            const Vec3 lo{pl.normal.x >= 0 ? n.box.min.x : n.box.max.x, pl.normal.y >= 0 ? n.box.min.y : n.box.max.y,
                          pl.normal.z >= 0 ? n.box.min.z : n.box.max.z};
            if (dot(pl.normal, hi) < pl.offset - tol || dot(pl.normal, lo) > pl.offset + tol) continue;
            if (n.count > 0) {
                for (uint32_t k = n.first; k < n.first + n.count; ++k)
                    if (std::fabs(dot(pl.normal, points_[order_[k]]) - pl.offset) <= tol) out.push_back(order_[k]);
            } else {
                stack.push_back(n.left);
                stack.push_back(n.right);
            }
        }
    }

private:
    struct Node {
        Box box;
        uint32_t first = 0, count = 0;  // leaves (count > 0): order_[first, first + count)
        uint32_t left = 0, right = 0;   // inner nodes
    };
    // Median splits: the depth is log2 of the point count, so recursion is bounded.
    uint32_t build(uint32_t begin, uint32_t end) {
        const uint32_t index = uint32_t(nodes_.size());
        nodes_.push_back({});
        Box box;
        for (uint32_t k = begin; k < end; ++k) box.expand(points_[order_[k]]);
        nodes_[index].box = box;
        if (end - begin <= 8) {
            nodes_[index].first = begin, nodes_[index].count = end - begin;
            return index;
        }
        const Vec3 e = box.extent();
        const int axis = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
        const uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](uint32_t a, uint32_t b) {
            return axis == 0 ? points_[a].x < points_[b].x : axis == 1 ? points_[a].y < points_[b].y : points_[a].z < points_[b].z;
        });
        const uint32_t left = build(begin, mid);
        const uint32_t right = build(mid, end);
        nodes_[index].left = left, nodes_[index].right = right;
        return index;
    }

    const std::vector<Vec3>& points_;
    std::vector<uint32_t> order_;
    std::vector<Node> nodes_;
};

}  // namespace

PolygonSoup convex_faces(const ConvexPolyhedron& poly) { return convex_faces(poly, kRelativeTolerance); }

PolygonSoup convex_faces(const ConvexPolyhedron& poly, double relative_tolerance) {
    PolygonSoup soup;
    Box box;
    double max_abs = 0;
    for (const Vec3& v : poly.vertices) {
        box.expand(v);
        max_abs = std::max({max_abs, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    }
    const double tol = relative_tolerance * (box.diagonal() + max_abs);
    soup.points = distinct(poly.vertices, tol);
    const PointTree tree(soup.points);
    std::vector<std::pair<double, uint32_t>> ring;
    std::vector<uint32_t> near;
    std::set<std::vector<uint32_t>> seen_faces;  // the same plane twice would give the same face twice
    for (const Plane& pl : poly.planes) {
        near.clear();
        tree.near_plane(pl, tol, near);
        std::sort(near.begin(), near.end());
        if (near.size() < 3 || !seen_faces.insert(near).second) continue;
        ring.clear();
        Vec3 c;
        for (uint32_t i : near) ring.push_back({0, i}), c = c + soup.points[i];
        c = c / double(ring.size());
        // An in-plane basis (u, w) with u x w = n: increasing angle is counter-clockwise from outside.
        const Vec3 n = pl.normal;
        const Vec3 a = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const Vec3 u = normalize(cross(a, n));
        const Vec3 w = cross(n, u);
        for (auto& [angle, i] : ring) {
            const Vec3 d = soup.points[i] - c;
            angle = std::atan2(dot(d, w), dot(d, u));
        }
        std::sort(ring.begin(), ring.end());
        // Start at the lexicographically smallest corner: a choice made by the points alone, so
        // the same solid gives the same faces whatever order its vertices come in.
        const auto lowest = std::min_element(ring.begin(), ring.end(), [&](const auto& x, const auto& y) {
            const Vec3 &a = soup.points[x.second], &b = soup.points[y.second];
            return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
        });
        std::rotate(ring.begin(), lowest, ring.end());
        std::vector<uint32_t> face;
        for (const auto& r : ring) face.push_back(r.second);
        soup.faces.push_back(std::move(face));
    }
    return soup;
}

namespace {

std::optional<TriangleMesh> closed_fan_mesh(PolygonSoup soup) {
    TriangleMesh mesh;
    mesh.vertices = std::move(soup.points);
    // Each directed edge once, its reverse once: +1 and -1 cancel edge by edge.
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (const auto& face : soup.faces) {
        for (size_t i = 0; i < face.size(); ++i) {
            const uint32_t a = face[i], b = face[(i + 1) % face.size()];
            if (a < b) ++edges[{a, b}];
            else --edges[{b, a}];
        }
        for (size_t i = 1; i + 1 < face.size(); ++i) mesh.triangles.push_back({face[0], face[i], face[i + 1]});
    }
    if (mesh.triangles.size() < 4) return std::nullopt;
    for (const auto& [edge, balance] : edges)
        if (balance != 0) return std::nullopt;
    return mesh;
}

}  // namespace

std::optional<TriangleMesh> convex_polyhedron_mesh(const ConvexPolyhedron& poly) {
    if (!poly.triangles.empty()) return TriangleMesh{poly.vertices, poly.triangles};
    for (double tolerance : {1e-10, kRelativeTolerance})
        if (std::optional<TriangleMesh> mesh = closed_fan_mesh(convex_faces(poly, tolerance))) return mesh;
    return std::nullopt;
}

}  // namespace csgray
