// The real openscad 2021.01 as the oracle for the in-process 2D shapes, 2D operations and
// extrusions (shapes_2d_test, clipper_2d_test, extrude_test): a .scad snippet exported as binary
// STL, read back corner by corner as openscad wrote it (float coordinates, its own winding), and
// compared with our output by vertex set, volume and closedness.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/tree.h"
#include "geometry/extrude.h"
#include "geometry/polygon2d.h"
#include "test_helpers.h"

namespace csgray::test::scad {

// Binary STL triangles as openscad wrote them, corners welded where their floats are equal.
inline TriangleMesh parse_binary_stl(const std::string& bytes) {
    TriangleMesh m;
    if (bytes.size() < 84) return m;
    uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() < 84 + size_t(n) * 50) return m;
    std::map<std::array<float, 3>, uint32_t> index;
    for (uint32_t t = 0; t < n; ++t) {
        std::array<uint32_t, 3> tri{};
        for (int c = 0; c < 3; ++c) {
            std::array<float, 3> f{};
            std::memcpy(f.data(), bytes.data() + 84 + size_t(t) * 50 + 12 + 12 * c, 12);
            for (float& x : f)
                if (x == 0) x = 0;
            auto [it, inserted] = index.try_emplace(f, uint32_t(m.vertices.size()));
            if (inserted) m.vertices.push_back({f[0], f[1], f[2]});
            tri[size_t(c)] = it->second;
        }
        m.triangles.push_back(tri);
    }
    return m;
}

// openscad's binary STL of `scad` (a 3D model); fails the test when openscad fails.
inline TriangleMesh openscad_mesh(const TempDir& dir, const std::string& scad) {
    const std::string in = dir.file("model.scad"), out = dir.file("model.stl");
    std::remove(out.c_str());
    write_file(in, scad + "\n");
    std::string log;
    const int rc = run_command("openscad --export-format binstl -o " + out + " " + in + " 2>&1", &log);
    EXPECT_EQ(rc, 0) << scad << "\n" << log;
    return parse_binary_stl(read_file(out));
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
    double scale = 1e-30;
    for (const Vec3& p : theirs) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    const double tol = rel_tol * scale;
    auto near_any = [&](const Vec3& p, const std::vector<Vec3>& set) {
        return std::any_of(set.begin(), set.end(), [&](const Vec3& q) { return length(p - q) <= tol; });
    };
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

}  // namespace csgray::test::scad
