// The real openscad 2021.01 as the oracle for the tests of what csgray evaluates itself (2D shapes
// and operations, extrusions, hull, minkowski, surface, the OFF reader, faceted fidelity and the
// in-process node kinds): a .scad text or file exported by openscad as binary STL, read back
// (float corners, welded where equal), and the checks those tests share to compare it with ours
// by vertex set, volume and closedness. One copy, so every test reads openscad's output the same way.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/tree.h"
#include "geometry/extrude.h"
#include "geometry/polygon2d.h"
#include "importers/openscad/stl_reader.h"
#include "test_helpers.h"

namespace csgray::test::scad {

// Six times the signed volume of each triangle's tetrahedron with the origin, summed: the
// enclosed volume of a closed mesh wound outward, computed here rather than by the code under test.
inline double volume(const TriangleMesh& m) {
    double v6 = 0;
    for (const auto& t : m.triangles) v6 += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
    return v6 / 6;
}

inline bool has_near(const std::vector<Vec3>& set, const Vec3& p, double tol) {
    return std::any_of(set.begin(), set.end(), [&](const Vec3& q) { return length(p - q) <= tol; });
}

// Points closer than tol are one point (the first one kept).
inline std::vector<Vec3> distinct(const std::vector<Vec3>& points, double tol) {
    std::vector<Vec3> out;
    for (const Vec3& p : points)
        if (!has_near(out, p, tol)) out.push_back(p);
    return out;
}

// The largest coordinate magnitude, at least `at_least`: what relative tolerances scale with.
inline double coordinate_scale(const std::vector<Vec3>& points, double at_least = 0) {
    double scale = at_least;
    for (const Vec3& v : points) scale = std::max({scale, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return scale;
}

// The two vertex sets are equal within tol: ours repeats no point, has as many distinct points
// as openscad's, and every point of each has a partner in the other.
inline void expect_same_vertices(const std::vector<Vec3>& ours, const std::vector<Vec3>& theirs, double tol) {
    const std::vector<Vec3> a = distinct(ours, tol), b = distinct(theirs, tol);
    EXPECT_EQ(a.size(), ours.size()) << "ours repeats a vertex";
    EXPECT_EQ(a.size(), b.size());
    for (const Vec3& v : a) EXPECT_TRUE(has_near(b, v, tol)) << "ours only: " << v.x << " " << v.y << " " << v.z;
    for (const Vec3& v : b) EXPECT_TRUE(has_near(a, v, tol)) << "openscad's only: " << v.x << " " << v.y << " " << v.z;
}

// Runs openscad on the .scad file `in`, exporting `out` (the format from its extension unless
// `format` names one); the failure carries openscad's log.
inline ::testing::AssertionResult openscad_export(const std::string& in, const std::string& out,
                                                  const std::string& format = "") {
    std::remove(out.c_str());  // a stale export must not pass for this one
    std::string log;
    const std::string as = format.empty() ? "" : "--export-format " + format + " ";
    const int rc = run_command("openscad " + as + "-o " + out + " " + in + " 2>&1", &log);
    if (rc != 0) return ::testing::AssertionFailure() << "openscad " << in << " -> " << out << " exited " << rc << "\n" << log;
    return ::testing::AssertionSuccess();
}

// openscad's binary STL of the .scad file `scad_path`, as dir/<name>.stl, read back by the STL
// reader (corners welded where their floats are equal, degenerate triangles dropped, outward).
// A failed export or read is a test failure and gives an empty mesh.
inline TriangleMesh openscad_file_mesh(const TempDir& dir, const std::string& scad_path, const std::string& name = "model") {
    const std::string stl = dir.file(name + ".stl");
    TriangleMesh m;
    const ::testing::AssertionResult exported = openscad_export(scad_path, stl, "binstl");
    EXPECT_TRUE(exported);
    if (!exported) return m;
    const Status st = openscad::read_stl_file(stl, m);
    EXPECT_TRUE(st.ok) << st.to_string();
    return m;
}

// The same for the .scad text `scad` (a 3D model), written to dir/<name>.scad first.
inline TriangleMesh openscad_mesh(const TempDir& dir, const std::string& scad, const std::string& name = "model") {
    const std::string in = dir.file(name + ".scad");
    write_file(in, scad + "\n");
    SCOPED_TRACE(scad);
    return openscad_file_mesh(dir, in, name);
}

// A 2D shape's points as openscad has them: the bottom face of its 1 mm linear_extrude.
inline std::vector<geometry::Vec2> openscad_points_2d(const TempDir& dir, const std::string& scad_2d, double* area = nullptr) {
    const TriangleMesh m = openscad_mesh(dir, "linear_extrude(height = 1) " + scad_2d);
    std::vector<geometry::Vec2> out;
    for (const Vec3& v : m.vertices)
        if (v.z == 0) out.push_back({v.x, v.y});
    if (area) *area = geometry::signed_volume(m);
    return out;
}

inline std::vector<geometry::Vec2> points_of(const geometry::Polygon2d& p) {
    std::vector<geometry::Vec2> out;
    for (const auto& o : p.outlines) out.insert(out.end(), o.points.begin(), o.points.end());
    return out;
}

// Our doubles rounded to float (as openscad's STL rounds its own), duplicates removed.
inline std::vector<Vec3> float_set(const std::vector<Vec3>& points) {
    std::vector<std::array<float, 3>> f;
    for (const Vec3& p : points) {
        std::array<float, 3> q{float(p.x), float(p.y), float(p.z)};
        for (float& x : q)
            if (x == 0) x = 0;
        f.push_back(q);
    }
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    std::vector<Vec3> out;
    for (const auto& q : f) out.push_back({q[0], q[1], q[2]});
    return out;
}

inline std::vector<Vec3> lift(const std::vector<geometry::Vec2>& points) {
    std::vector<Vec3> out;
    for (const auto& p : points) out.push_back({p.x, p.y, 0});
    return out;
}

// Same distinct points within rel_tol of the larger coordinate magnitude: every point of each
// set has a partner in the other, and the counts agree.
inline ::testing::AssertionResult same_point_set(const std::vector<Vec3>& ours_raw, const std::vector<Vec3>& theirs_raw,
                                                 double rel_tol = 1e-6) {
    const std::vector<Vec3> ours = float_set(ours_raw), theirs = float_set(theirs_raw);
    const double tol = rel_tol * coordinate_scale(theirs, 1e-30);
    auto near_any = [&](const Vec3& p, const std::vector<Vec3>& set) { return has_near(set, p, tol); };
    for (const Vec3& p : ours)
        if (!near_any(p, theirs))
            return ::testing::AssertionFailure() << "our point (" << p.x << ", " << p.y << ", " << p.z
                                                 << ") is not openscad's (" << ours.size() << " vs " << theirs.size() << " points)";
    for (const Vec3& p : theirs)
        if (!near_any(p, ours))
            return ::testing::AssertionFailure() << "openscad's point (" << p.x << ", " << p.y << ", " << p.z
                                                 << ") is missing (" << ours.size() << " vs " << theirs.size() << " points)";
    if (ours.size() != theirs.size())
        return ::testing::AssertionFailure() << ours.size() << " distinct points, openscad has " << theirs.size();
    return ::testing::AssertionSuccess();
}

// Every directed edge used once and its reverse once: closed, and consistently oriented.
inline ::testing::AssertionResult closed_and_oriented(const TriangleMesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (const auto& t : m.triangles)
        for (int i = 0; i < 3; ++i) ++edges[{t[size_t(i)], t[size_t((i + 1) % 3)]}];
    for (const auto& [e, count] : edges) {
        if (count != 1) return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " used " << count << " times";
        auto it = edges.find({e.second, e.first});
        if (it == edges.end() || it->second != 1)
            return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " has no opposite";
    }
    return ::testing::AssertionSuccess();
}

// Parallel rays over the model's bounds from one direction, as a width x width grid: the pixels
// on which a model's depths are compared with those of openscad's mesh.
inline std::vector<Ray> grid_rays(const Box& bounds, Vec3 dir, int width) {
    dir = dir / length(dir);
    Vec3 u = cross(dir, std::fabs(dir.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0});
    u = u / length(u);
    const Vec3 v = cross(u, dir);
    const double size = bounds.diagonal();
    const Vec3 c = bounds.center() - dir * size;
    std::vector<Ray> rays;
    for (int y = 0; y < width; ++y)
        for (int x = 0; x < width; ++x) {
            const double s = ((x + 0.5) / width - 0.5) * size, t = ((y + 0.5) / width - 0.5) * size;
            rays.push_back({c + u * s + v * t, dir, 0});
        }
    return rays;
}

// Calls each(k) for every facet-interior pixel k of a width x width grid of hits, and returns how
// many there are: the pixel and its 8 neighbours hit one primitive with one normal. At silhouettes
// and facet edges a float-rounded corner of openscad's STL may move the hit. The normals may differ
// by 1e-5: a many-planed facet solid is traced as a mesh, whose triangles of one facet get normals
// from float corners (1e-7 apart); neighbour facets of a 100-segment circle are 3.6 degrees apart.
template <class Each>
int for_each_facet_interior_pixel(const std::vector<RayHit>& hits, int width, Each&& each) {
    int count = 0;
    for (int y = 1; y + 1 < width; ++y)
        for (int x = 1; x + 1 < width; ++x) {
            const size_t k = size_t(y) * size_t(width) + size_t(x);
            const RayHit& h = hits[k];
            if (!h.hit()) continue;
            bool interior = true;
            for (int dy = -1; dy <= 1 && interior; ++dy)
                for (int dx = -1; dx <= 1 && interior; ++dx) {
                    const RayHit& n = hits[size_t(y + dy) * size_t(width) + size_t(x + dx)];
                    interior = n.hit() && n.primitive == h.primitive && length(n.normal - h.normal) < 1e-5;
                }
            if (!interior) continue;
            ++count;
            each(k);
        }
    return count;
}

}  // namespace csgray::test::scad
