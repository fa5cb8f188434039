// hull_3d against the real openscad 2021.01 (hull() of faceted primitives: the same vertex set,
// the same volume up to the STL's float rounding), against exact volumes, and as a seeded property:
// every input point inside, every vertex an input point, closed, outward and convex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "geometry/hull_3d.h"
#include "geometry/openscad_facets.h"
#include "geometry/polyhedron.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;
namespace scad = csgray::test::scad;

namespace {

using scad::distinct;
using scad::openscad_mesh;
using scad::volume;

void add_translated(std::vector<Vec3>& out, const std::vector<Vec3>& points, Vec3 t) {
    for (const Vec3& p : points) out.push_back(p + t);
}

std::vector<Vec3> cube_corners(Vec3 size, Vec3 at = {}) {
    std::vector<Vec3> c;
    for (int k = 0; k < 8; ++k) c.push_back(at + Vec3{k & 1 ? size.x : 0, k & 2 ? size.y : 0, k & 4 ? size.z : 0});
    return c;
}

// Closed, outward, convex, every point inside or on it, every vertex one of the points.
void expect_valid_hull(const std::vector<Vec3>& points, const TriangleMesh& h) {
    const EdgeReport e = check_edges(h.triangles);
    EXPECT_TRUE(e.closed());
    EXPECT_EQ(e.misoriented, 0u);
    EXPECT_GT(volume(h), 0);
    EXPECT_TRUE(is_convex(h));
    Box box;
    for (const Vec3& p : points) box.expand(p);
    const double tol = 1e-9 * box.diagonal();
    for (const Vec3& v : h.vertices)
        EXPECT_TRUE(std::find_if(points.begin(), points.end(), [&](const Vec3& p) {
                        return p.x == v.x && p.y == v.y && p.z == v.z;
                    }) != points.end());
    for (const auto& t : h.triangles) {
        const Vec3 a = h.vertices[t[0]];
        const Vec3 n = normalize(cross(h.vertices[t[1]] - a, h.vertices[t[2]] - a));
        for (const Vec3& p : points) ASSERT_LE(dot(n, p - a), tol);
    }
}

TEST(Hull3d, PrimitivesMatchOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    struct Case {
        std::string scad;
        std::vector<Vec3> points;
    };
    std::vector<Case> cases;
    {
        Case c{"hull() { sphere(r = 1, $fn = 8); translate([3, 1, 0]) sphere(r = 0.5, $fn = 10); }", {}};
        add_translated(c.points, openscad_sphere(1, 8).points, {});
        add_translated(c.points, openscad_sphere(0.5, 10).points, {3, 1, 0});
        cases.push_back(c);
    }
    {
        Case c{"hull() { cylinder(r = 1, h = 2, $fn = 7); translate([2, 2, 1]) cylinder(r1 = 1.5, r2 = 0, h = 3, $fn = 5);"
               " translate([-1, 3, -2]) cube([1, 2, 0.5]); }",
               {}};
        add_translated(c.points, openscad_cylinder(1, 1, 0, 2, 7).points, {});
        add_translated(c.points, openscad_cylinder(1.5, 0, 0, 3, 5).points, {2, 2, 1});
        add_translated(c.points, cube_corners({1, 2, 0.5}, {-1, 3, -2}), {});
        cases.push_back(c);
    }
    {
        // Inner corners lie on the hull's faces: neither hull keeps them.
        Case c{"hull() { cube(1); translate([2, 0, 0]) cube(1); translate([0.5, 0.5, 0]) cube([1, 0.5, 1]); }", {}};
        add_translated(c.points, cube_corners({1, 1, 1}), {});
        add_translated(c.points, cube_corners({1, 1, 1}, {2, 0, 0}), {});
        add_translated(c.points, cube_corners({1, 0.5, 1}, {0.5, 0.5, 0}), {});
        cases.push_back(c);
    }
    {
        Case c{"hull() { translate([0, 0, 5]) sphere(r = 2, $fn = 12); cylinder(r = 3, h = 1, center = true, $fn = 16); }", {}};
        add_translated(c.points, openscad_sphere(2, 12).points, {0, 0, 5});
        add_translated(c.points, openscad_cylinder(3, 3, -0.5, 0.5, 16).points, {});
        cases.push_back(c);
    }
    for (size_t i = 0; i < cases.size(); ++i) {
        SCOPED_TRACE(cases[i].scad);
        TriangleMesh ours;
        Status st = hull_3d(cases[i].points, ours);
        ASSERT_TRUE(st.ok) << st.to_string();
        expect_valid_hull(cases[i].points, ours);
        const TriangleMesh theirs = openscad_mesh(dir, cases[i].scad, "h" + std::to_string(i));
        scad::expect_same_vertices(ours.vertices, theirs.vertices, 1e-6 * scad::coordinate_scale(theirs.vertices));
        // openscad's corners are floats: its volume carries their rounding (~1e-7).
        EXPECT_NEAR(volume(ours), volume(theirs), 1e-6 * volume(ours));
    }
}

TEST(Hull3d, ExactVolumes) {
    // Two unit cubes 2 apart: the box [0,3] x [0,1] x [0,1].
    std::vector<Vec3> pts = cube_corners({1, 1, 1});
    add_translated(pts, cube_corners({1, 1, 1}), {2, 0, 0});
    TriangleMesh h;
    ASSERT_TRUE(hull_3d(pts, h).ok);
    EXPECT_EQ(h.vertices.size(), 8u);
    EXPECT_NEAR(volume(h), 3.0, 3e-9);
    // A hexagonal prism: (3 sqrt 3 / 2) r^2 h.
    ASSERT_TRUE(hull_3d(openscad_cylinder(2, 2, 0, 5, 6).points, h).ok);
    EXPECT_EQ(h.vertices.size(), 12u);
    EXPECT_NEAR(volume(h), 1.5 * std::sqrt(3.0) * 4 * 5, 1e-9 * 52);
    // A regular tetrahedron's corners of a cube: a third of the cube.
    ASSERT_TRUE(hull_3d({{0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}}, h).ok);
    EXPECT_EQ(h.triangles.size(), 4u);
    EXPECT_NEAR(volume(h), 1.0 / 3, 1e-12);
}

TEST(Hull3d, FlatInputIsEmptyAsInOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // openscad itself: hull() of flat cubes is an empty object.
    const std::string scad = dir.file("flat.scad"), stl = dir.file("flat.stl");
    test::write_file(scad, "hull() { cube([1, 1, 0]); translate([2, 0, 0]) cube([1, 1, 0]); }\n");
    std::string log;
    test::run_command("openscad --export-format binstl -o " + stl + " " + scad, &log);
    EXPECT_NE(log.find("Current top level object is empty"), std::string::npos) << log;
    std::vector<Vec3> pts = cube_corners({1, 1, 0});
    add_translated(pts, cube_corners({1, 1, 0}), {2, 0, 0});
    TriangleMesh h;
    Status st = hull_3d(pts, h);
    EXPECT_TRUE(st.ok) << st.to_string();
    EXPECT_TRUE(h.vertices.empty() && h.triangles.empty());
}

TEST(Hull3d, DegenerateInputGivesEmptyOrError) {
    TriangleMesh h;
    h.vertices.push_back({1, 2, 3});
    EXPECT_TRUE(hull_3d({}, h).ok);
    EXPECT_TRUE(h.vertices.empty());
    EXPECT_TRUE(hull_3d({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, h).ok);  // 3 points: OpenSCAD's "<= 3"
    EXPECT_TRUE(h.triangles.empty());
    EXPECT_TRUE(hull_3d({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, h).ok);  // one point
    EXPECT_TRUE(h.triangles.empty());
    EXPECT_TRUE(hull_3d({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {-1, -1, -1}}, h).ok);  // a line
    EXPECT_TRUE(h.triangles.empty());
    std::vector<Vec3> plane;
    for (int i = 0; i < 50; ++i) plane.push_back({std::cos(i * 0.7) * i, std::sin(i * 1.3) * 3, 2.5});
    EXPECT_TRUE(hull_3d(plane, h).ok);
    EXPECT_TRUE(h.triangles.empty());
    // A tilted plane too.
    for (Vec3& p : plane) p.z = 0.3 * p.x - 2 * p.y;
    EXPECT_TRUE(hull_3d(plane, h).ok);
    EXPECT_TRUE(h.triangles.empty());

    std::vector<Vec3> bad = cube_corners({1, 1, 1});
    bad[3].y = std::nan("");
    Status st = hull_3d(bad, h);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("point 3"), std::string::npos) << st.message;
    bad[3].y = kInfinity;
    EXPECT_FALSE(hull_3d(bad, h).ok);
    EXPECT_TRUE(h.triangles.empty());
}

TEST(Hull3d, DuplicatesAndInteriorPointsAreNotVertices) {
    std::vector<Vec3> pts = cube_corners({2, 2, 2});
    pts.insert(pts.end(), pts.begin(), pts.end());  // every corner twice
    std::mt19937_64 rng(7);
    for (int i = 0; i < 200; ++i) pts.push_back({test::uniform(rng, 0, 2), test::uniform(rng, 0, 2), test::uniform(rng, 0, 2)});
    pts.push_back({1, 1, 2});  // a face centre
    pts.push_back({1, 0, 0});  // an edge midpoint
    TriangleMesh h;
    ASSERT_TRUE(hull_3d(pts, h).ok);
    EXPECT_EQ(h.vertices.size(), 8u);
    EXPECT_NEAR(volume(h), 8.0, 1e-12);
    expect_valid_hull(pts, h);
}

TEST(Hull3d, QhullStaysSilent) {
    std::vector<Vec3> flat = cube_corners({1, 1, 0});
    TriangleMesh h;
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    Status a = hull_3d(flat, h);
    Status b = hull_3d(cube_corners({1, 1, 1}), h);
    const std::string out = testing::internal::GetCapturedStdout(), err = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(a.ok && b.ok);
    EXPECT_EQ(out, "");
    EXPECT_EQ(err, "");
}

TEST(Hull3d, RandomCloudsProperty) {
    const int cases = test::property_cases(60);
    for (int c = 0; c < cases; ++c) {
        std::mt19937_64 rng(1000 + c);
        const int n = 4 + int(rng() % 300);
        std::vector<Vec3> pts;
        const double s = std::pow(10.0, test::uniform(rng, -3, 3));
        const Vec3 offset{test::uniform(rng, -10, 10) * s, test::uniform(rng, -10, 10) * s, 0};
        for (int i = 0; i < n; ++i) {
            Vec3 p{test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), test::uniform(rng, -1, 1)};
            if (c % 3 == 1) p = normalize(p);                  // all extreme
            if (c % 3 == 2) p = Vec3{std::round(p.x * 2), std::round(p.y * 2), std::round(p.z * 2)};  // many repeats
            pts.push_back(p * s + offset);
        }
        SCOPED_TRACE("case " + std::to_string(c) + ", " + std::to_string(n) + " points");
        TriangleMesh h;
        Status st = hull_3d(pts, h);
        ASSERT_TRUE(st.ok) << st.to_string();
        if (c % 3 == 2 && h.triangles.empty()) continue;  // few grid points can be flat
        expect_valid_hull(pts, h);
        if (c % 3 == 1) {
            EXPECT_EQ(h.vertices.size(), distinct(pts, 0).size());
        }
    }
}

TEST(Hull3d, ThreadsGetTheSameHull) {
    std::vector<Vec3> pts;
    std::mt19937_64 rng(3);
    for (int i = 0; i < 2000; ++i) pts.push_back(test::random_unit(rng) * test::uniform(rng, 0.5, 1));
    TriangleMesh reference;
    ASSERT_TRUE(hull_3d(pts, reference).ok);
    std::vector<TriangleMesh> results(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int k = 0; k < 5; ++k) (void)hull_3d(pts, results[t]);
        });
    for (auto& t : threads) t.join();
    for (const TriangleMesh& r : results) {
        EXPECT_EQ(r.triangles, reference.triangles);
        EXPECT_EQ(r.vertices.size(), reference.vertices.size());
    }
}

TEST(Hull3d, IsConvexRejectsOthers) {
    TriangleMesh h;
    ASSERT_TRUE(hull_3d(cube_corners({1, 2, 3}), h).ok);
    EXPECT_TRUE(is_convex(h));
    TriangleMesh flipped = h;
    for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
    EXPECT_FALSE(is_convex(flipped));  // inside out
    TriangleMesh open = h;
    open.triangles.pop_back();
    EXPECT_FALSE(is_convex(open));
    // Two disjoint cubes: locally convex, but not one convex solid.
    TriangleMesh two = h;
    for (const Vec3& v : h.vertices) two.vertices.push_back(v + Vec3{5, 0, 0});
    for (const auto& t : h.triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
    EXPECT_FALSE(is_convex(two));
    // A dent: one corner pushed inside.
    TriangleMesh dent = h;
    for (Vec3& v : dent.vertices)
        if (v.x == 1 && v.y == 2 && v.z == 3) {
            v = {0.5, 1, 1.5};
        }
    EXPECT_FALSE(is_convex(dent));
    EXPECT_FALSE(is_convex(TriangleMesh{}));
}

}  // namespace
