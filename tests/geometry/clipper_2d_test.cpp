// 2D booleans, offset, hull and minkowski against the real openscad 2021.01 (the bottom face of
// a 1 mm linear_extrude of the result holds its points), and against independent math where
// there is a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "geometry/clipper_2d.h"
#include "geometry/openscad_facets.h"
#include "geometry/shapes_2d.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;
namespace scad = csgray::test::scad;

namespace {

// translate([dx, dy]) of a primitive: its points moved, as OpenSCAD's 2D transform moves them.
Polygon2d moved(Polygon2d p, double dx, double dy) {
    for (auto& o : p.outlines)
        for (auto& v : o.points) v = {v.x + dx, v.y + dy};
    return p;
}

void expect_same_as_openscad(const test::TempDir& dir, const Polygon2d& ours, const std::string& scad_2d) {
    double area = 0;
    const auto theirs = scad::openscad_points_2d(dir, scad_2d, &area);
    EXPECT_TRUE(scad::same_point_set(scad::lift(scad::points_of(ours)), scad::lift(theirs))) << scad_2d;
    EXPECT_NEAR(signed_area_2d(ours), area, 1e-6 * std::fabs(area)) << scad_2d;
}

TEST(Clipper2d, SanitizeMakesHolesClockwise) {
    Polygon2d p;
    // Outer and inner both counter-clockwise: even-odd makes the inner one a hole.
    ASSERT_TRUE(polygon_2d({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}}, {{0, 1, 2, 3}, {4, 5, 6, 7}}, p).ok);
    const Polygon2d s = sanitize_2d(p);
    ASSERT_EQ(s.outlines.size(), 2u);
    EXPECT_TRUE(s.sanitized);
    EXPECT_EQ(signed_area_2d(s), 12.0);  // 16 - 4, exact on the grid
    // A bow tie: two triangles of area 1 each.
    ASSERT_TRUE(polygon_2d({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}, p).ok);
    EXPECT_EQ(std::fabs(signed_area_2d(sanitize_2d(p))), 2.0);
}

TEST(Clipper2d, BooleansEqualOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const Polygon2d sq = square_2d({3, 2}, false), c = moved(circle_2d(1.2, 17), 3, 1), small = moved(square_2d({1, 5}, false), 1, -1);
    const std::string sq_s = "square([3, 2]);", c_s = "translate([3, 1]) circle(1.2, $fn = 17);",
                      small_s = "translate([1, -1]) square([1, 5]);";
    expect_same_as_openscad(dir, boolean_2d(BooleanOp::Union, {sq, c, small}), "union() { " + sq_s + c_s + small_s + " }");
    expect_same_as_openscad(dir, boolean_2d(BooleanOp::Difference, {sq, c, small}), "difference() { " + sq_s + c_s + small_s + " }");
    expect_same_as_openscad(dir, boolean_2d(BooleanOp::Intersection, {sq, c}), "intersection() { " + sq_s + c_s + " }");
    expect_same_as_openscad(dir, boolean_2d(BooleanOp::Intersection, {boolean_2d(BooleanOp::Union, {sq, small}), c, sq}),
                            "intersection() { union() { " + sq_s + small_s + " } " + c_s + sq_s + " }");
}

TEST(Clipper2d, BooleanEdgeCases) {
    EXPECT_TRUE(boolean_2d(BooleanOp::Union, {}).empty());
    const Polygon2d sq = square_2d({1, 1}, false);
    EXPECT_EQ(boolean_2d(BooleanOp::Difference, {sq}).outlines[0].points.size(), 4u);  // one child as it is
    EXPECT_TRUE(boolean_2d(BooleanOp::Difference, {Polygon2d{}, sq}).empty());
    EXPECT_EQ(signed_area_2d(boolean_2d(BooleanOp::Union, {Polygon2d{}, sq})), 1.0);
    EXPECT_TRUE(boolean_2d(BooleanOp::Intersection, {sq, moved(sq, 5, 0)}).empty());
    // NaN and out-of-range points: dropped with a warning, never a crash.
    Polygon2d bad = sq;
    bad.outlines[0].points[2].x = std::nan("");
    Polygon2d huge = moved(sq, 1e300, 0);
    Diagnostics warnings;
    EXPECT_EQ(signed_area_2d(boolean_2d(BooleanOp::Union, {bad, huge, moved(sq, 2, 0)}, &warnings)), 1.0);
    EXPECT_EQ(warnings.size(), 2u);
    EXPECT_TRUE(sanitize_2d(bad).empty());
    EXPECT_TRUE(offset_2d(sq, std::nan(""), OffsetJoin::Round, kOffsetMiterLimit, 0.1).empty());
}

TEST(Clipper2d, OffsetEqualsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const Polygon2d shape = boolean_2d(BooleanOp::Difference, {square_2d({4, 3}, false), moved(circle_2d(0.8, 9), 2, 1.5)});
    const std::string shape_s = "difference() { square([4, 3]); translate([2, 1.5]) circle(0.8, $fn = 9); }";
    struct Case {
        double delta;
        OffsetJoin join;
        double fn, fs, fa;
        std::string args;
    };
    for (const Case& c : {Case{0.5, OffsetJoin::Round, 16, 2, 12, "r = 0.5, $fn = 16"}, Case{0.5, OffsetJoin::Round, 0, 2, 12, "r = 0.5"},
                          Case{-0.3, OffsetJoin::Round, 0, 0.05, 5, "r = -0.3, $fs = 0.05, $fa = 5"},
                          Case{0.7, OffsetJoin::Miter, 0, 2, 12, "delta = 0.7"}, Case{-0.2, OffsetJoin::Miter, 0, 2, 12, "delta = -0.2"},
                          Case{0.6, OffsetJoin::Square, 0, 2, 12, "delta = 0.6, chamfer = true"}}) {
        const Polygon2d ours = offset_2d(shape, c.delta, c.join, kOffsetMiterLimit, offset_arc_tolerance(c.delta, c.fn, c.fs, c.fa));
        expect_same_as_openscad(dir, ours, "offset(" + c.args + ") " + shape_s);
    }
}

TEST(Clipper2d, OffsetArcToleranceGivesFragments) {
    // n segments per circle: |delta| (1 - cos(180 / n)).
    EXPECT_NEAR(offset_arc_tolerance(2, 8, 2, 12), 2 * (1 - std::cos(kPi / 8)), 1e-15);
    EXPECT_NEAR(offset_arc_tolerance(-2, 0, 2, 12), 2 * (1 - std::cos(kPi / 7)), 1e-15);  // 2 pi 2 / 2 -> 7
    // A miter offset of a square by 1 is the 4 x 4 square around it.
    const Polygon2d m = offset_2d(square_2d({2, 2}, false), 1, OffsetJoin::Miter, kOffsetMiterLimit, 0.1);
    EXPECT_EQ(signed_area_2d(m), 16.0);
}

TEST(Clipper2d, HullOrderAndPoints) {
    const Polygon2d h = hull_2d({square_2d({2, 2}, false), moved(square_2d({1, 1}, true), 1, 1), moved(square_2d({1, 1}, false), 3, 0)});
    ASSERT_EQ(h.outlines.size(), 1u);
    const std::vector<Vec2> expected = {{0, 0}, {4, 0}, {4, 1}, {2, 2}, {0, 2}};  // from the lowest leftmost, CCW
    ASSERT_EQ(h.outlines[0].points.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(h.outlines[0].points[i].x, expected[i].x) << i;
        EXPECT_EQ(h.outlines[0].points[i].y, expected[i].y) << i;
    }
    EXPECT_TRUE(hull_2d({}).empty());
    EXPECT_EQ(hull_2d({moved(Polygon2d{{Outline2d{{{1, 1}}}}}, 0, 0)}).outlines[0].points.size(), 1u);
}

TEST(Clipper2d, HullEqualsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    expect_same_as_openscad(dir, hull_2d({circle_2d(1, 11), moved(square_2d({1, 2}, false), 3, 0.5), moved(circle_2d(0.5, 6), 1, 3)}),
                            "hull() { circle(1, $fn = 11); translate([3, 0.5]) square([1, 2]); translate([1, 3]) circle(0.5, $fn = 6); }");
}

TEST(Clipper2d, MinkowskiEqualsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const Polygon2d frame = boolean_2d(BooleanOp::Difference, {square_2d({4, 4}, false), moved(square_2d({2, 2}, false), 1, 1)});
    expect_same_as_openscad(dir, minkowski_2d({square_2d({2, 1}, false), circle_2d(0.5, 8)}),
                            "minkowski() { square([2, 1]); circle(0.5, $fn = 8); }");
    expect_same_as_openscad(dir, minkowski_2d({frame, circle_2d(0.3, 10), square_2d({0.2, 0.2}, true)}),
                            "minkowski() { difference() { square(4); translate([1, 1]) square(2); } circle(0.3, $fn = 10); "
                            "square(0.2, center = true); }");
}

TEST(Clipper2d, MinkowskiAreaAndEmptyChildren) {
    // Square 2 x 1 plus a square of side 1 centred: a 3 x 2 rectangle.
    EXPECT_EQ(signed_area_2d(minkowski_2d({square_2d({2, 1}, false), square_2d({1, 1}, true)})), 6.0);
    EXPECT_TRUE(minkowski_2d({}).empty());
    // As in OpenSCAD: an empty last operand leaves nothing to union.
    EXPECT_TRUE(minkowski_2d({square_2d({2, 1}, false), Polygon2d{}}).empty());
    EXPECT_EQ(signed_area_2d(minkowski_2d({square_2d({2, 1}, false), square_2d({1, 1}, true), Polygon2d{}})), 6.0);
}

}  // namespace
