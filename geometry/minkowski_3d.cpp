#include "geometry/minkowski_3d.h"

#include <algorithm>
#include <string>

#include "geometry/hull_3d.h"

namespace csgray::geometry {

namespace {

// The corners a part's triangles use, in vertex order (OpenSCAD's CGAL polyhedron holds no others).
std::vector<Vec3> used_vertices(const TriangleMesh& part) {
    std::vector<char> used(part.vertices.size(), 0);
    for (const auto& t : part.triangles)
        for (uint32_t i : t)
            if (i < used.size()) used[i] = 1;
    std::vector<Vec3> out;
    for (size_t i = 0; i < used.size(); ++i)
        if (used[i]) out.push_back(part.vertices[i]);
    return out;
}

bool has_volume(const TriangleMesh& part) { return !part.triangles.empty(); }

// One fold step: every part of `a` summed with every part of `b`.
Status sum_step(const std::vector<TriangleMesh>& a, const std::vector<TriangleMesh>& b,
                std::vector<TriangleMesh>& out, const MinkowskiOptions& options) {
    out.clear();
    if (uint64_t(a.size()) * uint64_t(b.size()) > options.max_parts)
        return Status::error({}, "minkowski: " + std::to_string(uint64_t(a.size()) * b.size()) +
                                     " convex parts exceed the limit of " + std::to_string(options.max_parts));
    std::vector<std::vector<Vec3>> corners_b;
    for (const TriangleMesh& q : b) corners_b.push_back(used_vertices(q));
    std::vector<Vec3> sums;
    for (const TriangleMesh& p : a) {
        const std::vector<Vec3> corners_a = used_vertices(p);
        for (const std::vector<Vec3>& cb : corners_b) {
            const uint64_t n = uint64_t(corners_a.size()) * cb.size();
            if (n > options.max_points_per_hull)
                return Status::error({}, "minkowski: " + std::to_string(n) + " vertex sums exceed the limit of " +
                                             std::to_string(options.max_points_per_hull));
            // Same order as OpenSCAD's: each point of the first part with every point of the second.
            sums.clear();
            sums.reserve(n);
            for (const Vec3& u : corners_a)
                for (const Vec3& v : cb) sums.push_back(u + v);
            TriangleMesh hull;
            Status st = hull_3d(sums, hull);
            if (!st.ok) return Status::error(st.where, "minkowski: " + st.message);
            if (has_volume(hull)) out.push_back(std::move(hull));
        }
    }
    return Status::success();
}

}  // namespace

Status minkowski_with_convex(const TriangleMesh& solid, const TriangleMesh& convex, std::vector<TriangleMesh>& out_parts,
                             const MinkowskiOptions& options) {
    out_parts.clear();
    const std::vector<Vec3> corners = used_vertices(convex);
    if (corners.empty() || solid.triangles.empty()) return Status::success();
    if (uint64_t(solid.triangles.size()) + 1 > options.max_parts)
        return Status::error({}, "minkowski: " + std::to_string(solid.triangles.size() + 1) +
                                     " parts exceed the limit of " + std::to_string(options.max_parts));
    if (3 * uint64_t(corners.size()) > options.max_points_per_hull)
        return Status::error({}, "minkowski: " + std::to_string(3 * corners.size()) + " vertex sums exceed the limit of " +
                                     std::to_string(options.max_points_per_hull));
    TriangleMesh moved = solid;
    for (Vec3& v : moved.vertices) v = v + corners[0];
    out_parts.push_back(std::move(moved));
    std::vector<Vec3> sums;
    for (const auto& t : solid.triangles) {
        sums.clear();
        for (uint32_t k : t)
            for (const Vec3& c : corners) sums.push_back(solid.vertices[k] + c);
        TriangleMesh hull;
        Status st = hull_3d(sums, hull);
        if (!st.ok) return Status::error(st.where, "minkowski: " + st.message);
        if (has_volume(hull)) out_parts.push_back(std::move(hull));
    }
    return Status::success();
}

Status minkowski_3d(const std::vector<std::vector<TriangleMesh>>& children_convex_parts,
                    std::vector<TriangleMesh>& out_parts, const MinkowskiOptions& options) {
    out_parts.clear();
    std::vector<const std::vector<TriangleMesh>*> children;
    for (const auto& parts : children_convex_parts)
        if (std::any_of(parts.begin(), parts.end(), has_volume)) children.push_back(&parts);
    if (children.empty()) return Status::success();
    if (children.size() == 1) {
        out_parts = *children[0];
        return Status::success();
    }
    std::vector<TriangleMesh> running;
    for (const TriangleMesh& p : *children[0])
        if (has_volume(p)) running.push_back(p);
    std::vector<TriangleMesh> next;
    for (size_t c = 1; c < children.size(); ++c) {
        std::vector<TriangleMesh> parts;
        for (const TriangleMesh& p : *children[c])
            if (has_volume(p)) parts.push_back(p);
        Status st = sum_step(running, parts, next, options);
        if (!st.ok) return st;
        running.swap(next);
        // OpenSCAD's empty Nef: every later sum is empty too.
        if (running.empty()) return Status::success();
    }
    out_parts = std::move(running);
    return Status::success();
}

}  // namespace csgray::geometry
