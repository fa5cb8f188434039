// square_2d, circle_2d, polygon_2d and OpenSCAD's degree trigonometry, against independent math
// and the real openscad 2021.01 (the bottom face of a 1 mm linear_extrude of the shape holds its
// points as openscad evaluated them).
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

TEST(DegreeTrig, ExactAtSpecialAngles) {
    EXPECT_EQ(openscad_sin_degrees(30), 0.5);
    EXPECT_EQ(openscad_cos_degrees(60), 0.5);
    EXPECT_EQ(openscad_sin_degrees(180), 0.0);
    EXPECT_EQ(openscad_cos_degrees(90), 0.0);
    EXPECT_EQ(openscad_cos_degrees(270), 0.0);
    EXPECT_EQ(openscad_sin_degrees(-90), -1.0);
    EXPECT_EQ(openscad_sin_degrees(390), 0.5);
    EXPECT_EQ(openscad_sin_degrees(45), std::sqrt(0.5));
    EXPECT_EQ(openscad_cos_degrees(150), -std::sqrt(3.0) / 2);
    EXPECT_NEAR(openscad_sin_degrees(17), std::sin(17 * kPi / 180), 1e-16);
    EXPECT_TRUE(std::isnan(openscad_sin_degrees(INFINITY)));
    EXPECT_TRUE(std::isnan(openscad_cos_degrees(std::nan(""))));
}

TEST(Shapes2d, SquareCorners) {
    const Polygon2d s = square_2d({3, 2}, false);
    ASSERT_EQ(s.outlines.size(), 1u);
    const auto& p = s.outlines[0].points;
    ASSERT_EQ(p.size(), 4u);
    EXPECT_TRUE(p[0].x == 0 && p[0].y == 0 && p[1].x == 3 && p[1].y == 0 && p[2].x == 3 && p[2].y == 2 && p[3].x == 0 &&
                p[3].y == 2);
    EXPECT_TRUE(s.sanitized);
    const Polygon2d c = square_2d({3, 2}, true);
    EXPECT_EQ(c.outlines[0].points[0].x, -1.5);
    EXPECT_EQ(c.outlines[0].points[2].y, 1.0);
    EXPECT_TRUE(square_2d({0, 2}, false).empty());
    EXPECT_TRUE(square_2d({-1, 2}, false).empty());
    EXPECT_TRUE(square_2d({std::nan(""), 2}, false).empty());
    EXPECT_TRUE(square_2d({INFINITY, 2}, false).empty());
}

TEST(Shapes2d, CirclePoints) {
    const Polygon2d c = circle_2d(2, 12);
    ASSERT_EQ(c.outlines.size(), 1u);
    ASSERT_EQ(c.outlines[0].points.size(), 12u);
    for (int i = 0; i < 12; ++i) {
        EXPECT_NEAR(c.outlines[0].points[size_t(i)].x, 2 * std::cos(2 * kPi * i / 12), 1e-15);
        EXPECT_NEAR(c.outlines[0].points[size_t(i)].y, 2 * std::sin(2 * kPi * i / 12), 1e-15);
    }
    EXPECT_EQ(c.outlines[0].points[3].x, 0.0);  // 90 degrees exactly
    EXPECT_EQ(c.outlines[0].points[2].x, 1.0);  // cos 60 exactly
    EXPECT_TRUE(circle_2d(0, 12).empty());
    EXPECT_TRUE(circle_2d(std::nan(""), 12).empty());
    EXPECT_TRUE(circle_2d(1, 0).empty());
    EXPECT_TRUE(circle_2d(1, kMaxCirclePoints + 1).empty());
}

TEST(Shapes2d, EqualOpenscadsSanitizedPoints) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    struct Case {
        std::string scad;
        Polygon2d ours;
    };
    const std::vector<Case> cases = {
        {"square([3, 2]);", square_2d({3, 2}, false)},
        {"square([3.3, 2.7], center = true);", square_2d({3.3, 2.7}, true)},
        {"circle(r = 2.5, $fn = 7);", circle_2d(2.5, 7)},
        {"circle(r = 1.3, $fn = 30);", circle_2d(1.3, 30)},
        {"circle(r = 10);", circle_2d(10, openscad_fragments(10, 0, 2, 12))},
        {"circle(r = 0.7, $fs = 0.1, $fa = 3);", circle_2d(0.7, openscad_fragments(0.7, 0, 0.1, 3))},
    };
    for (const Case& c : cases) {
        double area = 0;
        const auto theirs = scad::openscad_points_2d(dir, c.scad, &area);
        // square() and circle() come out marked sanitized, so openscad keeps their exact points
        // (no trip through Clipper's grid).
        EXPECT_TRUE(scad::same_point_set(scad::lift(scad::points_of(c.ours)), scad::lift(theirs))) << c.scad;
        EXPECT_NEAR(signed_area_2d(c.ours), area, 1e-6 * area) << c.scad;
    }
}

TEST(Shapes2d, PolygonPathsAndBadIndices) {
    const std::vector<Vec2> pts = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}};
    Polygon2d p;
    ASSERT_TRUE(polygon_2d(pts, {}, p).ok);
    ASSERT_EQ(p.outlines.size(), 1u);
    EXPECT_EQ(p.outlines[0].points.size(), 8u);
    EXPECT_FALSE(p.sanitized);

    Diagnostics warnings;
    ASSERT_TRUE(polygon_2d(pts, {{0, 1, 2, 3}, {4, 5, 6, 7, 8, -1}}, p, &warnings).ok);
    ASSERT_EQ(p.outlines.size(), 2u);
    EXPECT_EQ(p.outlines[1].points.size(), 4u);  // the bad indices skipped, as openscad does
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0].message, "Point index 8 is out of bounds (from paths[1][4])");
    EXPECT_EQ(warnings[1].message, "Point index 4294967295 is out of bounds (from paths[1][5])");

    ASSERT_TRUE(polygon_2d({{0, 0}, {1, 1}}, {}, p).ok);  // under 3 points: nothing
    EXPECT_TRUE(p.empty());
    ASSERT_TRUE(polygon_2d({}, {}, p).ok);
    EXPECT_TRUE(p.empty());

    const Status inf = polygon_2d({{0, 0}, {INFINITY, 1}, {1, 0}}, {}, p);
    EXPECT_FALSE(inf.ok);
    EXPECT_EQ(inf.message, "Unable to convert points[1] = [inf, 1] to a vec2 of numbers");
    EXPECT_TRUE(p.empty());
    EXPECT_FALSE(polygon_2d({{0, 0}, {std::nan(""), 1}, {1, 0}}, {}, p).ok);
}

TEST(Shapes2d, PolygonWithHoleEqualsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::vector<Vec2> pts = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3.5, 3}, {3, 1}, {9, 9}};
    Polygon2d p;
    // The hole wound either way, a bad index skipped: openscad's even-odd sanitize makes it a hole.
    ASSERT_TRUE(polygon_2d(pts, {{0, 1, 2, 3}, {4, 5, 6, 7, 12}}, p).ok);
    double area = 0;
    const auto theirs = scad::openscad_points_2d(
        dir, "polygon(points = [[0,0],[4,0],[4,4],[0,4],[1,1],[1,3],[3.5,3],[3,1],[9,9]], paths = [[0,1,2,3],[4,5,6,7,12]]);",
        &area);
    const Polygon2d s = sanitize_2d(p);
    EXPECT_TRUE(scad::same_point_set(scad::lift(scad::points_of(s)), scad::lift(theirs)));
    EXPECT_NEAR(signed_area_2d(s), 16 - 4.5, 1e-9);  // the square minus the quadrilateral (shoelace by hand)
    EXPECT_NEAR(area, 16 - 4.5, 1e-6);
}

}  // namespace
