// linear_extrude_mesh and rotate_extrude_mesh against the real openscad 2021.01: the same points
// (as a set, after float rounding), the same volume, and a closed mesh wound outward. The 2D
// inputs are built the way OpenSCAD builds them (shapes_2d, then clipper_2d), so a failure here
// can also come from those, whose own tests say which.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "geometry/clipper_2d.h"
#include "geometry/extrude.h"
#include "geometry/openscad_facets.h"
#include "geometry/shapes_2d.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::geometry;
namespace scad = csgray::test::scad;

namespace {

// difference() { square(4, center = true); circle(1, $fn = 12); }, as OpenSCAD evaluates it.
Polygon2d square_with_hole() {
    return boolean_2d(BooleanOp::Difference, {square_2d({4, 4}, true), sanitize_2d(circle_2d(1, 12))});
}
const char* kSquareWithHole = "difference() { square(4, center = true); circle(1, $fn = 12); }";

std::string linear_scad(const LinearExtrude& p, const std::string& child) {
    std::ostringstream s;
    s.precision(17);
    s << "linear_extrude(height = " << p.height << ", center = " << (p.center ? "true" : "false") << ", twist = " << p.twist
      << ", scale = [" << p.scale.x << ", " << p.scale.y << "]";
    if (p.slices > 0) s << ", slices = " << p.slices;
    s << ", $fn = " << p.fn << ", $fs = " << p.fs << ", $fa = " << p.fa << ") " << child;
    return s.str();
}

void expect_matches_openscad(const test::TempDir& dir, const TriangleMesh& ours, const std::string& scad_text) {
    const TriangleMesh theirs = scad::openscad_mesh(dir, scad_text);
    ASSERT_FALSE(theirs.triangles.empty()) << scad_text;
    EXPECT_TRUE(scad::same_point_set(ours.vertices, theirs.vertices)) << scad_text;
    const double v_ours = signed_volume(ours), v_theirs = signed_volume(theirs);
    EXPECT_GT(v_ours, 0) << scad_text;
    // openscad's corners are floats: its volume carries their rounding, about 1e-7.
    EXPECT_NEAR(v_ours, v_theirs, 2e-6 * std::fabs(v_theirs)) << scad_text;
    EXPECT_TRUE(scad::closed_and_oriented(ours)) << scad_text;
}

TEST(LinearExtrude, StraightEqualsOpenscadAndAreaTimesHeight) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const Polygon2d shape = square_with_hole();
    for (bool center : {false, true}) {
        LinearExtrude p;
        p.height = 3;
        p.center = center;
        TriangleMesh m;
        ASSERT_TRUE(linear_extrude_mesh(shape, p, m).ok);
        // A prism: exactly the base's (shoelace) area times the height.
        EXPECT_NEAR(signed_volume(m), signed_area_2d(shape) * 3, 1e-9 * signed_area_2d(shape) * 3);
        expect_matches_openscad(dir, m, linear_scad(p, kSquareWithHole));
    }
}

TEST(LinearExtrude, TwistAndScaleEqualOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const Polygon2d shape = square_with_hole();
    struct Case {
        double twist;
        int slices;
        Vec2 scale;
        double fn;
    };
    for (const Case& c : {Case{90, 7, {0.5, 1}, 0}, Case{-200, 0, {1, 1}, 0}, Case{45, 0, {0.3, 0.3}, 0},
                          Case{120, 0, {2, 2}, 16}, Case{0, 0, {0.5, 1.5}, 0}, Case{0, 0, {0.5, 1.5}, 5},
                          Case{360, 0, {1, 1}, 7}}) {
        LinearExtrude p;
        p.height = 3;
        p.twist = c.twist;
        p.slices = c.slices;
        p.scale = c.scale;
        p.fn = c.fn;
        TriangleMesh m;
        ASSERT_TRUE(linear_extrude_mesh(shape, p, m).ok);
        expect_matches_openscad(dir, m, linear_scad(p, kSquareWithHole));
    }
}

// A hull's outline reaches the extrusion unsanitized (OpenSCAD marks it so and extrudes it as it
// stands, its points unrounded by Clipper's grid).
TEST(LinearExtrude, UnsanitizedHullEqualsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    Polygon2d far = circle_2d(0.5, 7);
    for (auto& v : far.outlines[0].points) v.x += 2;
    const Polygon2d hull = hull_2d({circle_2d(1, 9), far});
    ASSERT_FALSE(hull.sanitized);
    LinearExtrude p;
    p.height = 2;
    p.twist = 60;
    p.scale = {0.7, 0.7};
    TriangleMesh m;
    ASSERT_TRUE(linear_extrude_mesh(hull, p, m).ok);
    expect_matches_openscad(dir, m, linear_scad(p, "hull() { circle(1, $fn = 9); translate([2, 0]) circle(0.5, $fn = 7); }"));
}

// OpenSCAD's slice rules, counted on its own output: the distinct heights are slices + 1.
TEST(LinearExtrude, DefaultSlicesAreOpenscads) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const Polygon2d shape = square_2d({3, 1}, false);
    struct Case {
        double twist;
        Vec2 scale;
        double fn, fs, fa;
    };
    for (const Case& c : {Case{90, {1, 1}, 0, 2, 12}, Case{720, {1, 1}, 0, 0.5, 5}, Case{30, {1, 1}, 10, 2, 12},
                          Case{100, {0.5, 0.5}, 0, 0.3, 3}, Case{100, {1.5, 1.5}, 0, 0.3, 3}, Case{0, {2, 1}, 0, 0.4, 12},
                          Case{0, {2, 1}, 6, 2, 12}, Case{50, {2, 1}, 0, 1, 2}}) {
        LinearExtrude p;
        p.height = 5;
        p.twist = c.twist;
        p.scale = c.scale;
        p.fn = c.fn;
        p.fs = c.fs;
        p.fa = c.fa;
        const std::string text = linear_scad(p, "square([3, 1]);");
        const TriangleMesh theirs = scad::openscad_mesh(dir, text);
        std::set<float> heights;
        for (const Vec3& v : theirs.vertices) heights.insert(float(v.z));
        EXPECT_EQ(linear_extrude_slices(shape, p) + 1, int(heights.size())) << text;
    }
}

// Random star-shaped polygons, some with a hole, random extrusion parameters (fixed seed).
TEST(LinearExtrude, RandomPolygonsEqualOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    std::mt19937_64 rng(20210131);
    const int cases = test::property_cases(10);
    for (int k = 0; k < cases; ++k) {
        const int n = 3 + int(rng() % 7);
        std::vector<Vec2> pts;
        std::ostringstream poly;
        poly.precision(17);
        poly << "polygon([";
        for (int i = 0; i < n; ++i) {
            const double a = 2 * kPi * (i + test::uniform(rng, 0.1, 0.9)) / n, r = test::uniform(rng, 1, 3);
            pts.push_back({r * std::cos(a) + 0.5, r * std::sin(a)});
            poly << (i ? ", " : "") << "[" << pts.back().x << ", " << pts.back().y << "]";
        }
        poly << "]);";
        Polygon2d raw;
        ASSERT_TRUE(polygon_2d(pts, {}, raw).ok);
        Polygon2d shape = sanitize_2d(raw);
        std::string child = poly.str();
        if (rng() % 2) {
            shape = boolean_2d(BooleanOp::Difference, {shape, sanitize_2d(circle_2d(0.4, 6))});
            child = "difference() { " + child + " circle(0.4, $fn = 6); }";
        }
        LinearExtrude p;
        p.height = test::uniform(rng, 0.5, 4);
        p.center = rng() % 2;
        p.twist = rng() % 3 ? test::uniform(rng, -270, 270) : 0;
        p.slices = rng() % 2 ? 1 + int(rng() % 9) : 0;
        p.scale = rng() % 2 ? Vec2{test::uniform(rng, 0.2, 2), test::uniform(rng, 0.2, 2)} : Vec2{1, 1};
        TriangleMesh m;
        ASSERT_TRUE(linear_extrude_mesh(shape, p, m).ok);
        expect_matches_openscad(dir, m, linear_scad(p, child));
    }
}

TEST(LinearExtrude, BadInput) {
    LinearExtrude p;
    TriangleMesh m;
    EXPECT_TRUE(linear_extrude_mesh(Polygon2d{}, p, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    p.height = 0;  // openscad: an empty object
    EXPECT_TRUE(linear_extrude_mesh(square_2d({1, 1}, false), p, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    p.height = -2;
    EXPECT_TRUE(linear_extrude_mesh(square_2d({1, 1}, false), p, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    p.height = std::nan("");
    EXPECT_FALSE(linear_extrude_mesh(square_2d({1, 1}, false), p, m).ok);
    p.height = 1;
    p.twist = INFINITY;
    EXPECT_FALSE(linear_extrude_mesh(square_2d({1, 1}, false), p, m).ok);
    p.twist = 0;
    Polygon2d bad = square_2d({1, 1}, false);
    bad.outlines[0].points[1].x = std::nan("");
    EXPECT_FALSE(linear_extrude_mesh(bad, p, m).ok);
    // A huge slice count is refused before anything is allocated.
    p.slices = 2000000000;
    const Status st = linear_extrude_mesh(square_2d({1, 1}, false), p, m);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("limit"), std::string::npos) << st.message;
    EXPECT_TRUE(m.triangles.empty());
    // Twist with $fa = 0: OpenSCAD divides by it; the count saturates instead of overflowing.
    LinearExtrude q;
    q.twist = 90;
    q.fa = 0;
    EXPECT_GE(linear_extrude_slices(square_2d({1, 1}, false), q), 1);
}

// Scale 0 on one axis: OpenSCAD's top collapses to a segment and drops the triangles it would
// make flat; the points still agree.
TEST(LinearExtrude, ZeroScalePointsEqualOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    LinearExtrude p;
    p.height = 2;
    p.scale = {0, 1};
    TriangleMesh m;
    ASSERT_TRUE(linear_extrude_mesh(square_2d({2, 2}, true), p, m).ok);
    const TriangleMesh theirs = scad::openscad_mesh(dir, linear_scad(p, "square(2, center = true);"));
    EXPECT_TRUE(scad::same_point_set(m.vertices, theirs.vertices));
    EXPECT_NEAR(signed_volume(m), 4.0, 1e-12);  // half the 2 x 2 x 2 box: a wedge
}

std::string rotate_scad(const RotateExtrude& p, const std::string& child) {
    std::ostringstream s;
    s.precision(17);
    s << "rotate_extrude(angle = " << p.angle << ", $fn = " << p.fn << ", $fs = " << p.fs << ", $fa = " << p.fa << ") " << child;
    return s.str();
}

TEST(RotateExtrude, EqualsOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    struct Case {
        const char* scad;
        Polygon2d shape;
        double angle, fn;
    };
    const Polygon2d ring = boolean_2d(BooleanOp::Difference, {square_2d({2, 3}, false), sanitize_2d(circle_2d(0.5, 10))});
    const Polygon2d moved = [&] {
        Polygon2d p = ring;
        for (auto& o : p.outlines)
            for (auto& v : o.points) v.x += 2;
        return p;
    }();
    const Polygon2d left = [&] {  // mirrored to x < 0
        Polygon2d p = square_2d({1.5, 2}, false);
        for (auto& v : p.outlines[0].points) v.x = -1 - v.x;
        return sanitize_2d(p);
    }();
    const char* ring_scad = "translate([2, 0]) difference() { square([2, 3]); circle(0.5, $fn = 10); }";
    const char* left_scad = "translate([-1, 0]) mirror([1, 0]) square([1.5, 2]);";
    for (const Case& c : {Case{ring_scad, moved, 360, 0}, Case{ring_scad, moved, 90, 0}, Case{ring_scad, moved, -120, 9},
                          Case{ring_scad, moved, 270, 0}, Case{left_scad, left, 360, 8}, Case{left_scad, left, 100, 0},
                          Case{left_scad, left, -60, 12}, Case{"square([1, 2]);", square_2d({1, 2}, false), 360, 6},
                          Case{"square([1, 2]);", square_2d({1, 2}, false), 45, 0}}) {
        RotateExtrude p;
        p.angle = c.angle;
        p.fn = c.fn;
        TriangleMesh m;
        const Status st = rotate_extrude_mesh(c.shape, p, m);
        ASSERT_TRUE(st.ok) << st.to_string();
        expect_matches_openscad(dir, m, rotate_scad(p, c.scad));
    }
}

TEST(RotateExtrude, FragmentsFollowTheLargestX) {
    RotateExtrude p;  // $fa 12, $fs 2
    Polygon2d far = square_2d({1, 1}, false);
    for (auto& v : far.outlines[0].points) v.x += 9;  // x up to 10: min(30, 31.4) -> 30
    EXPECT_EQ(rotate_extrude_fragments(far, p), 30);
    p.angle = 90;
    EXPECT_EQ(rotate_extrude_fragments(far, p), 7);  // 30 / 4, truncated
    p.angle = 1;
    EXPECT_EQ(rotate_extrude_fragments(far, p), 1);
    p.angle = 720;  // out of range: a full turn
    EXPECT_EQ(rotate_extrude_fragments(far, p), 30);
}

TEST(RotateExtrude, BadInput) {
    RotateExtrude p;
    TriangleMesh m;
    // Across the y axis: openscad's own message.
    const Status st = rotate_extrude_mesh(square_2d({2, 2}, true), p, m);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.message, "all points for rotate_extrude() must have the same X coordinate sign (range is -1.00 -> 1.00)");
    EXPECT_TRUE(m.triangles.empty());
    p.angle = 0;
    EXPECT_TRUE(rotate_extrude_mesh(square_2d({1, 1}, false), p, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    p.angle = 360;
    EXPECT_TRUE(rotate_extrude_mesh(Polygon2d{}, p, m).ok);
    EXPECT_TRUE(m.triangles.empty());
    p.angle = std::nan("");
    EXPECT_FALSE(rotate_extrude_mesh(square_2d({1, 1}, false), p, m).ok);
    p.angle = 360;
    p.fn = 1e9;
    EXPECT_FALSE(rotate_extrude_mesh(square_2d({1, 1}, false), p, m).ok);  // over the triangle limit
}

// The shape touching the axis: the rings there collapse to points, and the mesh stays closed.
TEST(RotateExtrude, TouchingTheAxisStaysClosed) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    for (double angle : {360.0, 200.0}) {
        RotateExtrude p;
        p.angle = angle;
        p.fn = 16;
        TriangleMesh m;
        ASSERT_TRUE(rotate_extrude_mesh(square_2d({1, 2}, false), p, m).ok);
        expect_matches_openscad(dir, m, rotate_scad(p, "square([1, 2]);"));
        // A cylinder of 16 sides (or its 200 degree part): the polygon's area times the height.
        const double full = 16 * 0.5 * std::sin(2 * kPi / 16) * 2;
        if (angle == 360) {
            EXPECT_NEAR(signed_volume(m), full, 1e-12);
        }
    }
}

}  // namespace
