// The OFF reader: openscad's own `-o x.off` export read back (the same solid as openscad's STL of
// the model, and as openscad's import() of that file), polygon faces (convex and not), CGAL's
// header forms, and located errors for malformed files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/polyhedron.h"
#include "importers/openscad/off_reader.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::openscad;
namespace scad = csgray::test::scad;

namespace {

using scad::has_near;
using scad::volume;

void expect_closed(const TriangleMesh& m) {
    const geometry::EdgeReport e = geometry::check_edges(m.triangles);
    EXPECT_TRUE(e.closed());
    EXPECT_EQ(e.misoriented, 0u);
    EXPECT_GT(volume(m), 0);
}

// Same vertex set within tol and the same volume within rel.
void expect_same_solid(const TriangleMesh& a, const TriangleMesh& b, double tol, double rel) {
    for (const Vec3& v : a.vertices) EXPECT_TRUE(has_near(b.vertices, v, tol)) << v.x << " " << v.y << " " << v.z;
    for (const Vec3& v : b.vertices) EXPECT_TRUE(has_near(a.vertices, v, tol)) << v.x << " " << v.y << " " << v.z;
    EXPECT_NEAR(volume(a), volume(b), rel * std::fabs(volume(b)));
}

TEST(OffReader, OpenscadExportRoundTrip) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::vector<std::string> models = {
        "difference() { cube(2); translate([1, 1, 1]) cube(2); }",
        "sphere(r = 3, $fn = 9);",
        "union() { cylinder(r = 1, h = 3, $fn = 8); translate([0, 0, 1]) rotate([0, 90, 0]) cylinder(r = 0.5, h = 3, center = true, $fn = 6); }",
    };
    for (size_t i = 0; i < models.size(); ++i) {
        SCOPED_TRACE(models[i]);
        const std::string n = std::to_string(i), off = dir.file(n + ".off");
        const TriangleMesh model = scad::openscad_mesh(dir, models[i], n);  // writes n.scad
        ASSERT_FALSE(model.triangles.empty());
        ASSERT_TRUE(scad::openscad_export(dir.file(n + ".scad"), off));
        const TriangleMesh imported = scad::openscad_mesh(dir, "import(\"" + off + "\");", n + "b");
        ASSERT_FALSE(imported.triangles.empty());
        TriangleMesh ours;
        Status st = read_off_file(off, ours);
        ASSERT_TRUE(st.ok) << st.to_string();
        expect_closed(ours);
        // The OFF text carries openscad's printed digits, the STL floats: both near 1e-6.
        const double scale = scad::coordinate_scale(model.vertices, 1);
        expect_same_solid(ours, model, 1e-5 * scale, 1e-5);
        expect_same_solid(ours, imported, 1e-6 * scale, 1e-6);
    }
}

TEST(OffReader, PolygonFacesAndHeaderForms) {
    // A unit cube of quads, with comments, colours after faces and a vertex no face uses.
    const std::string cube =
        "OFF\n# a cube\n9 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n5 5 5\n"
        "4 0 3 2 1 255 0 0\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7 # last\n";
    TriangleMesh m;
    Status st = parse_off(cube, "cube.off", m);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_EQ(m.triangles.size(), 12u);
    expect_closed(m);
    EXPECT_NEAR(volume(m), 1.0, 1e-15);
    // Inward winding is turned outward.
    std::string inward = "OFF 4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n";
    ASSERT_TRUE(parse_off(inward, "t.off", m).ok);
    EXPECT_NEAR(volume(m), 1.0 / 6, 1e-15);
    // Homogeneous 4OFF (w divides); colour COFF vertices.
    ASSERT_TRUE(parse_off("4OFF 4 4 6\n0 0 0 2\n2 0 0 2\n0 2 0 2\n0 0 2 2\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n", "t.off", m).ok);
    EXPECT_NEAR(volume(m), 1.0 / 6, 1e-15);
    ASSERT_TRUE(parse_off("COFF 4 4 6\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n0 0 1 1 1 1 1\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n", "t.off", m).ok);
    EXPECT_NEAR(volume(m), 1.0 / 6, 1e-15);
}

TEST(OffReader, NonConvexFacesAreEarClipped) {
    // An L-shaped prism (three unit squares, height 2): its two L faces are non-convex hexagons,
    // which a fan from their first corner would cover wrongly.
    const std::string off =
        "OFF\n12 8 0\n"
        "0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n"
        "0 0 2\n2 0 2\n2 1 2\n1 1 2\n1 2 2\n0 2 2\n"
        // Bottom (counter-clockwise seen from below) and top, from the corner (2, 0): a fan from
        // there has triangles that leave the L and wind backwards.
        "6 1 0 5 4 3 2\n6 7 8 9 10 11 6\n"
        "4 0 1 7 6\n4 1 2 8 7\n4 2 3 9 8\n4 3 4 10 9\n4 4 5 11 10\n4 5 0 6 11\n";
    TriangleMesh m;
    Status st = parse_off(off, "l.off", m);
    ASSERT_TRUE(st.ok) << st.to_string();
    expect_closed(m);
    EXPECT_NEAR(volume(m), 6.0, 1e-12);
    if (test::have_openscad()) {
        // openscad's import() of the same file: the same solid.
        test::TempDir dir;
        test::write_file(dir.file("l.off"), off);
        const TriangleMesh theirs = scad::openscad_mesh(dir, "import(\"" + dir.file("l.off") + "\");", "l");
        ASSERT_FALSE(theirs.triangles.empty());
        expect_same_solid(m, theirs, 1e-6, 1e-9);
    }
    // Every triangle faces outward: the bottom's down, the top's up.
    for (const auto& t : m.triangles) {
        const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
        const Vec3 n = cross(b - a, c - a);
        if (a.z == 0 && b.z == 0 && c.z == 0) {
            EXPECT_LT(n.z, 0);
        }
        if (a.z == 2 && b.z == 2 && c.z == 2) {
            EXPECT_GT(n.z, 0);
        }
    }
}

TEST(OffReader, MalformedFilesAreLocatedErrors) {
    const std::string head = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    struct Case {
        std::string text;
        int line;
        std::string says;
    };
    const std::vector<Case> cases = {
        {head + "3 0 1 2\n3 0 3 1\n3 1 3 7\n3 0 2 3\n", 9, "out of range"},
        {head + "3 0 1 2\n3 0 3 1\n3 1 3 2\n", 10, "file ends in face 3"},
        {"OFF\n4 4 6\n0 0 0\n1 zero 0\n0 1 0\n0 0 1\n", 4, "malformed coordinate"},
        {"OFF\n4 4 6\n0 0 0\n1 nan 0\n0 1 0\n0 0 1\n", 4, "non-finite"},
        {head + "2 0 1\n", 7, "at least 3"},
        {head + "3 0 1 1\n", 7, "twice"},
        {"PLY\n", 1, "not an OFF file"},
        {"4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n", 1, "missing OFF header"},  // CGAL: "Missing header"

        {"OFF BINARY\n", 1, "binary OFF"},
        {"OFF\n4\n", 3, "missing"},
        {"OFF\n4000000000 1 0\n", 2, "vertices but has only"},
        {"OFF\n4 -3 0\n", 2, "expected a count"},
    };
    for (size_t i = 0; i < cases.size(); ++i) {
        SCOPED_TRACE(cases[i].text);
        TriangleMesh m;
        Status st = parse_off(cases[i].text, "bad.off", m);
        EXPECT_FALSE(st.ok);
        EXPECT_EQ(st.where.file, "bad.off");
        EXPECT_EQ(st.where.line, cases[i].line) << st.to_string();
        EXPECT_NE(st.message.find(cases[i].says), std::string::npos) << st.to_string();
        EXPECT_TRUE(m.triangles.empty());
    }
    // An open surface (a face missing) is refused, as CGAL's builder would make it unusable.
    TriangleMesh m;
    Status st = parse_off(head.substr(0, 4) + "4 3 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 1 3 2\n", "open.off", m);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("closed"), std::string::npos) << st.to_string();
    // Counts beyond the triangle limit are refused before anything is allocated.
    OffReadOptions options;
    options.limits.mesh_triangles = 3;
    st = parse_off(head + "3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n", "t.off", m, options);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("--max-triangles"), std::string::npos) << st.to_string();
    EXPECT_FALSE(read_off_file("/nonexistent/x.off", m).ok);
}

}  // namespace
