// minkowski_3d against the real openscad 2021.01 (minkowski() of faceted primitives: the same
// vertices, the same volume up to the STL's float rounding) and against exact volumes of sums
// worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/hull_3d.h"
#include "geometry/minkowski_3d.h"
#include "geometry/openscad_facets.h"
#include "geometry/polyhedron.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;
namespace scad = csgray::test::scad;

namespace {

using scad::openscad_mesh;
using scad::volume;

// A convex part as the hull of its points (openscad's primitives are convex PolySets).
TriangleMesh part(const std::vector<Vec3>& points, Vec3 at = {}) {
    std::vector<Vec3> moved;
    for (const Vec3& p : points) moved.push_back(p + at);
    TriangleMesh m;
    Status st = hull_3d(moved, m);
    EXPECT_TRUE(st.ok) << st.to_string();
    return m;
}

std::vector<Vec3> cube_corners(Vec3 size) {
    std::vector<Vec3> c;
    for (int k = 0; k < 8; ++k) c.push_back({k & 1 ? size.x : 0, k & 2 ? size.y : 0, k & 4 ? size.z : 0});
    return c;
}

void expect_like_openscad(const std::vector<TriangleMesh>& parts, const TriangleMesh& theirs) {
    ASSERT_EQ(parts.size(), 1u);
    const TriangleMesh& ours = parts[0];
    EXPECT_TRUE(is_convex(ours));
    scad::expect_same_vertices(ours.vertices, theirs.vertices, 1e-6 * scad::coordinate_scale(theirs.vertices));
    EXPECT_NEAR(volume(ours), volume(theirs), 1e-6 * volume(ours));
}

TEST(Minkowski3d, SlabAndCylinderMatchOpenscadAndExactVolume) {
    std::vector<TriangleMesh> out;
    Status st = minkowski_3d({{part(cube_corners({10, 10, 1}))}, {part(openscad_cylinder(2, 2, 0, 1, 12).points)}}, out);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(out.size(), 1u);
    // (square 10 + 12-gon of radius 2) x height 2: 100 + 12 (the 12-gon) + 4 sides * 10 * 2.
    EXPECT_NEAR(volume(out[0]), 384.0, 384e-9);
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    expect_like_openscad(out, openscad_mesh(dir, "minkowski() { cube([10, 10, 1]); cylinder(r = 2, h = 1, $fn = 12); }", "slab"));
}

TEST(Minkowski3d, SphereAndCubeMatchOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    std::vector<TriangleMesh> out;
    ASSERT_TRUE(minkowski_3d({{part(openscad_sphere(2, 8).points)}, {part(cube_corners({3, 4, 5}))}}, out).ok);
    expect_like_openscad(out, openscad_mesh(dir, "minkowski() { sphere(r = 2, $fn = 8); cube([3, 4, 5]); }", "sc"));
    // Three children, folded from the first.
    ASSERT_TRUE(minkowski_3d({{part(openscad_sphere(1, 10).points)},
                              {part(cube_corners({2, 1, 1}), {1, 0, 0})},
                              {part(openscad_cylinder(0.5, 0.2, 0, 2, 7).points)}},
                             out)
                    .ok);
    expect_like_openscad(out, openscad_mesh(dir,
                                            "minkowski() { sphere(r = 1, $fn = 10); translate([1, 0, 0]) cube([2, 1, 1]);"
                                            " cylinder(r1 = 0.5, r2 = 0.2, h = 2, $fn = 7); }",
                                            "three"));
}

TEST(Minkowski3d, NonConvexChildAsPartsCoversTheSum) {
    // An L of two boxes (each a convex part) plus a unit cube: the L grown by 1 in +x, +y, +z.
    const std::vector<TriangleMesh> l = {part(cube_corners({3, 1, 1})), part(cube_corners({1, 3, 1}))};
    std::vector<TriangleMesh> out;
    ASSERT_TRUE(minkowski_3d({l, {part(cube_corners({1, 1, 1}))}}, out).ok);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_NEAR(volume(out[0]), 4 * 2 * 2, 1e-12);  // [0,4] x [0,2] x [0,2]
    EXPECT_NEAR(volume(out[1]), 2 * 4 * 2, 1e-12);
    for (const TriangleMesh& m : out) EXPECT_TRUE(is_convex(m));
    // Folding a third child keeps every pair: 2 x 1 x 2 parts.
    ASSERT_TRUE(minkowski_3d({l, {part(cube_corners({1, 1, 1}))}, l}, out).ok);
    EXPECT_EQ(out.size(), 4u);
}

TEST(Minkowski3d, EmptyAndSingleChildrenAsOpenscad) {
    std::vector<TriangleMesh> out;
    ASSERT_TRUE(minkowski_3d({}, out).ok);
    EXPECT_TRUE(out.empty());
    const TriangleMesh cube = part(cube_corners({1, 2, 3}));
    // Empty children are dropped; one left is the result unchanged.
    ASSERT_TRUE(minkowski_3d({{}, {cube}, {TriangleMesh{}}}, out).ok);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].triangles, cube.triangles);
    // A flat sum (two squares in one plane, as parts of no volume) adds nothing.
    TriangleMesh flat;
    flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    flat.triangles = {{0, 1, 2}, {0, 2, 1}};
    ASSERT_TRUE(minkowski_3d({{flat}, {flat}}, out).ok);
    EXPECT_TRUE(out.empty());
    // A sum of 3 points or fewer (a point plus a segment) is skipped, as openscad's "<= 3".
    TriangleMesh point;
    point.vertices = {{0, 0, 0}};
    point.triangles = {{0, 0, 0}};
    ASSERT_TRUE(minkowski_3d({{point}, {point}}, out).ok);
    EXPECT_TRUE(out.empty());
}

TEST(Minkowski3d, LimitsAreCheckedFirst) {
    const TriangleMesh ball = part(openscad_sphere(1, 30).points);
    MinkowskiOptions options;
    options.max_points_per_hull = 1000;
    std::vector<TriangleMesh> out;
    Status st = minkowski_3d({{ball}, {ball}}, out, options);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("exceed the limit"), std::string::npos) << st.message;
    options = {};
    options.max_parts = 3;
    const std::vector<TriangleMesh> two = {ball, ball};
    st = minkowski_3d({two, two}, out, options);
    EXPECT_FALSE(st.ok);
    // A non-finite vertex is refused by the hull.
    TriangleMesh bad = part(cube_corners({1, 1, 1}));
    bad.vertices[2].x = std::nan("");
    EXPECT_FALSE(minkowski_3d({{bad}, {ball}}, out).ok);
}

}  // namespace
