// Polyhedron leaves that are not valid closed meshes: the exact path does what the real openscad
// 2021.01 render does with the same .scad (issue 19, point 4). Each test renders the model with
// `openscad -o x.stl` and with `csgray convert x.scad y.stl`, and compares the two STLs' volumes
// (computed here from the triangles) and csgray's warning or error, which must name the polyhedron
// by file:line:col. What openscad prints is asserted too, so a different openscad shows up as such.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#include "importers/openscad/stl_reader.h"
#include "openscad_oracle.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// A 10 mm cube's corners; faces in openscad's order (clockwise seen from outside).
const char* kCorners = "[[0,0,0],[10,0,0],[10,10,0],[0,10,0],[0,0,10],[10,0,10],[10,10,10],[0,10,10]]";
// The cube without its top face ([7,6,5,4]): open, 4 border edges.
const char* kOpenCubeFaces = "[[0,1,2,3],[4,5,1,0],[5,6,2,1],[6,7,3,2],[7,4,0,3]]";

std::string polyhedron(const std::string& points, const std::string& faces) {
    return "polyhedron(points=" + points + ", faces=" + faces + ");";
}

struct Export {
    int rc = -1;
    std::string log;
    TriangleMesh mesh;
};

// `command` run, its log, and the STL `out` it wrote when it succeeded.
Export run_export(const std::string& command, const std::string& out) {
    Export r;
    r.rc = test::run_command(command + " 2>&1", &r.log);
    if (r.rc == 0) {
        EXPECT_TRUE(openscad::read_stl_file(out, r.mesh).ok) << r.log;
    }
    return r;
}

// openscad's export of `scad` (written as dir/name.scad).
Export openscad_run(const test::TempDir& dir, const std::string& scad, const std::string& name) {
    const std::string in = dir.file(name + ".scad"), out = dir.file(name + "_openscad.stl");
    test::write_file(in, scad + "\n");
    return run_export("openscad --export-format binstl -o " + out + " " + in, out);
}

// csgray's exact mesh of the same file (written by openscad_run first).
Export csgray_run(const test::TempDir& dir, const std::string& name) {
    const std::string in = dir.file(name + ".scad"), out = dir.file(name + "_csgray.stl");
    return run_export(test::csgray_binary() + " convert --no-cache " + in + " " + out, out);
}

bool has(const std::string& log, const std::string& text) { return log.find(text) != std::string::npos; }

// The line of `log` that holds `text` ("" if none).
std::string line_with(const std::string& log, const std::string& text) {
    const size_t at = log.find(text);
    if (at == std::string::npos) return "";
    const size_t begin = log.rfind('\n', at), end = log.find('\n', at);
    return log.substr(begin == std::string::npos ? 0 : begin + 1, end == std::string::npos ? std::string::npos : end - (begin == std::string::npos ? 0 : begin + 1));
}

// csgray's warning or error holding `text` names the polyhedron: "csgray: [warning: ]PATH.scad (exported .csg):LINE:COL: ...".
::testing::AssertionResult located(const std::string& log, const std::string& text, const std::string& scad_path, bool warning) {
    const std::string line = line_with(log, text);
    const std::string prefix = std::string("csgray: ") + (warning ? "warning: " : "") + scad_path + " (exported .csg):";
    if (line.rfind(prefix, 0) != 0) return ::testing::AssertionFailure() << "no line \"" << prefix << "L:C: ..." << text << "\" in:\n" << log;
    const std::string rest = line.substr(prefix.size());
    int l = 0, c = 0;
    if (std::sscanf(rest.c_str(), "%d:%d:", &l, &c) != 2 || l < 1 || c < 1)
        return ::testing::AssertionFailure() << "no line:col in " << line;
    return ::testing::AssertionSuccess();
}

// The same solid: volumes within float rounding of openscad's STL corners.
void expect_same_volume(const Export& csgray, const Export& openscad) {
    const double ours = test::scad::volume(csgray.mesh), theirs = test::scad::volume(openscad.mesh);
    EXPECT_NEAR(ours, theirs, 1e-6 * std::max(1.0, std::fabs(theirs))) << csgray.log << "\n--- openscad:\n" << openscad.log;
}

// Both programs on `scad` (written as dir/name.scad): openscad's export must succeed with
// `volume`, csgray's with the same volume; their runs, for the checks of what each said.
struct Both {
    Export openscad, csgray;
};
Both run_both(const test::TempDir& dir, const std::string& scad, const std::string& name, double volume) {
    Both b;
    b.openscad = openscad_run(dir, scad, name);
    EXPECT_EQ(b.openscad.rc, 0) << b.openscad.log;
    EXPECT_NEAR(test::scad::volume(b.openscad.mesh), volume, 1e-6) << b.openscad.log;
    b.csgray = csgray_run(dir, name);
    EXPECT_EQ(b.csgray.rc, 0) << b.csgray.log;
    expect_same_volume(b.csgray, b.openscad);
    return b;
}

TEST(MeshRepair, OpenPolyhedronBesideACubeIsLeftOutAsOpenscadDoes) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // The cube without its top face, beside a cube: openscad refuses the open one and goes on.
    const std::string scad = "cube(10);\ntranslate([20,0,0]) " +
                             polyhedron(kCorners, kOpenCubeFaces);
    const auto [o, c] = run_both(dir, scad, "open", 1000);
    EXPECT_TRUE(has(o.log, "The given mesh is not closed! Unable to convert to CGAL_Nef_Polyhedron.")) << o.log;
    EXPECT_TRUE(located(c.log, "the mesh is not closed (4 border edges): left out of the result, as OpenSCAD's render leaves it out",
                        dir.file("open.scad"), true));
}

TEST(MeshRepair, OpenPolyhedronAsTheWholeModelIsAnErrorWhereOpenscadExportsItOpen) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // No boolean: openscad never converts it to a Nef polyhedron and writes its 5 faces as they are.
    const Export o = openscad_run(dir, polyhedron(kCorners, kOpenCubeFaces), "alone");
    ASSERT_EQ(o.rc, 0) << o.log;
    EXPECT_FALSE(has(o.log, "not closed")) << o.log;
    EXPECT_EQ(o.mesh.triangles.size(), 10u);
    const Export c = csgray_run(dir, "alone");
    EXPECT_NE(c.rc, 0) << c.log;
    EXPECT_TRUE(located(c.log, "the mesh is not closed and is the whole model", dir.file("alone.scad"), false));
}

// A second convert is served from the mesh cache and says again what was left out, at the leaf.
TEST(MeshRepair, CachedMeshRepeatsTheRepairWarning) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string in = dir.file("cached.scad");
    test::write_file(in, "cube(10);\ntranslate([20,0,0]) " +
                             polyhedron(kCorners, kOpenCubeFaces) + "\n");
    const std::string cmd = "CSGRAY_CACHE_DIR=" + dir.file("cache") + " " + test::csgray_binary() + " convert " + in + " ";
    std::string first, second;
    ASSERT_EQ(test::run_command(cmd + dir.file("a.stl") + " 2>&1", &first), 0) << first;
    ASSERT_EQ(test::run_command(cmd + dir.file("b.stl") + " 2>&1", &second), 0) << second;
    EXPECT_TRUE(has(second, "mesh read from the cache")) << second;
    EXPECT_TRUE(located(first, "left out of the result", in, true));
    EXPECT_TRUE(located(second, "left out of the result", in, true));
    EXPECT_EQ(line_with(first, "left out of the result"), line_with(second, "left out of the result"));
    EXPECT_EQ(test::read_file(dir.file("a.stl")), test::read_file(dir.file("b.stl")));
}

TEST(MeshRepair, OpenPolyhedronAsMinuendEmptiesTheDifferenceAsOpenscadDoes) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string scad = "difference() { " + polyhedron(kCorners, kOpenCubeFaces) +
                             " translate([5,5,5]) cube(10); }\ncube(5);";
    const Export c = run_both(dir, scad, "minuend", 125).csgray;  // only cube(5) is left
    EXPECT_TRUE(located(c.log, "left out of the result", dir.file("minuend.scad"), true));
}

TEST(MeshRepair, FaceWoundAgainstItsNeighboursLeavesThePolyhedronOutAsOpenscadDoes) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // The bottom face reversed: openscad's builder skips the faces that clash with it, the rest is
    // open, and the object is left out; the cube beside it stays.
    const std::string scad = "difference() { " + polyhedron(kCorners, "[[3,2,1,0],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2],[7,4,0,3]]") +
                             " translate([5,5,5]) cube(10); }\ntranslate([30,0,0]) cube(5);";
    const auto [o, c] = run_both(dir, scad, "wound", 125);
    EXPECT_TRUE(has(o.log, "The given mesh is not closed!")) << o.log;
    EXPECT_TRUE(located(c.log, "skipped (each would make the surface non-manifold", dir.file("wound.scad"), true));
    EXPECT_TRUE(has(line_with(c.log, "skipped (each would"), "left out of the result")) << c.log;
}

// Two cubes in one polyhedron sharing only an edge (used by four faces): openscad's builder skips
// the faces that would make it non-manifold, the rest is open, and it is left out; an imported
// STL with a facet missing is left out the same way.
TEST(MeshRepair, EdgeSharingPolyhedronAndOpenImportAreLeftOutAsOpenscadDoes) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string cube_stl = dir.file("cube.stl");
    test::write_file(dir.file("cube.scad"), "cube(10);\n");
    ASSERT_TRUE(test::scad::openscad_export(dir.file("cube.scad"), cube_stl, "asciistl"));
    // The ASCII STL without its last facet.
    std::string text = test::read_file(cube_stl);
    const size_t last = text.rfind("facet normal");
    ASSERT_NE(last, std::string::npos);
    text = text.substr(0, last) + "endsolid OpenSCAD_Model\n";
    test::write_file(dir.file("open.stl"), text);
    const std::string edge_pair =
        "polyhedron(points=[[0,0,0],[10,0,0],[10,10,0],[0,10,0],[0,0,10],[10,0,10],[10,10,10],[0,10,10],"
        "[20,10,0],[20,20,0],[10,20,0],[20,10,10],[20,20,10],[10,20,10]], faces=[[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],"
        "[6,7,3,2],[7,4,0,3],[2,8,9,10],[6,11,8,2],[13,12,11,6],[11,12,9,8],[12,13,10,9],[13,6,2,10]]);\ntranslate([40,0,0]) cube(5);";
    const std::string open_import = "cube(10);\ntranslate([20,0,0]) import(\"" + dir.file("open.stl") + "\");";
    for (const auto& [name, scad, volume] :
         {std::tuple<std::string, std::string, double>{"edge_pair", edge_pair, 125}, {"open_import", open_import, 1000}}) {
        SCOPED_TRACE(name);
        const auto [o, c] = run_both(dir, scad, name, volume);
        EXPECT_TRUE(has(o.log, "The given mesh is not closed! Unable to convert to CGAL_Nef_Polyhedron.")) << o.log;
        EXPECT_TRUE(located(c.log, "left out of the result, as OpenSCAD's render leaves it out", dir.file(name + ".scad"), true));
    }
}

// Each face with its own four corners (as BOSL2's vnf_polyhedron of several pieces writes them):
// open by index, closed as a solid. openscad's render merges the corners at one point and keeps
// the cube; without the merge it would be left out and only the small cube stay.
TEST(MeshRepair, PolyhedronWithRepeatedCornersIsMergedAndKeptAsOpenscadDoes) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const int corners[6][4] = {{0, 1, 2, 3}, {4, 5, 1, 0}, {7, 6, 5, 4}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}};
    const char* xyz[8] = {"[0,0,0]", "[10,0,0]", "[10,10,0]", "[0,10,0]", "[0,0,10]", "[10,0,10]", "[10,10,10]", "[0,10,10]"};
    std::string points, faces;
    for (int f = 0; f < 6; ++f) {
        faces += std::string(f ? "," : "") + "[";
        for (int k = 0; k < 4; ++k) {
            points += std::string(points.empty() ? "" : ",") + xyz[corners[f][k]];
            faces += std::string(k ? "," : "") + std::to_string(4 * f + k);
        }
        faces += "]";
    }
    const std::string scad = polyhedron("[" + points + "]", "[" + faces + "]") + "\ntranslate([20,0,0]) cube(5);";
    const Export o = openscad_run(dir, scad, "repeated");
    ASSERT_EQ(o.rc, 0) << o.log;
    EXPECT_FALSE(has(o.log, "not closed")) << o.log;
    EXPECT_NEAR(test::scad::volume(o.mesh), 1125, 1e-6);
    const Export c = csgray_run(dir, "repeated");
    ASSERT_EQ(c.rc, 0) << c.log;
    expect_same_volume(c, o);
    EXPECT_TRUE(located(c.log, "16 corners at the same point as another merged, as OpenSCAD's render merges them",
                        dir.file("repeated.scad"), true));
}

TEST(MeshRepair, EveryFaceInwardIsTheSameSolidAsInOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string scad = "difference() { " + polyhedron(kCorners, "[[3,2,1,0],[0,1,5,4],[4,5,6,7],[1,2,6,5],[2,3,7,6],[3,0,4,7]]") +
                             " translate([5,5,5]) cube(10); }";
    run_both(dir, scad, "inward", 875);
}

TEST(MeshRepair, DuplicateAndZeroAreaFacesAreSkippedAsOpenscadDoes) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // Top and front split at (5,0,10) (a T-vertex on a straight edge), plus the zero-area face
    // [4,8,5] along that edge; and a cube with a repeated-corner face [4,5,6,6] doubling half its top.
    const std::string degenerate =
        "difference() { polyhedron(points=[[0,0,0],[10,0,0],[10,10,0],[0,10,0],[0,0,10],[10,0,10],[10,10,10],[0,10,10],[5,0,10]], "
        "faces=[[0,1,2,3],[4,8,5,1,0],[7,6,5,8,4],[5,6,2,1],[6,7,3,2],[7,4,0,3],[4,8,5]]); translate([5,5,5]) cube(10); }";
    const std::string duplicate = "difference() { " +
                                  polyhedron(kCorners, "[[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2],[7,4,0,3],[0,1,1],[4,5,6,6]]") +
                                  " translate([5,5,5]) cube(10); }";
    for (const auto& [name, scad] : {std::pair<std::string, std::string>{"degenerate", degenerate}, {"duplicate", duplicate}}) {
        SCOPED_TRACE(name);
        const auto [o, c] = run_both(dir, scad, name, 875);
        EXPECT_FALSE(has(o.log, "ERROR")) << o.log;
        EXPECT_TRUE(located(c.log, "1 triangle skipped (each would make the surface non-manifold", dir.file(std::string(name) + ".scad"), true));
        EXPECT_TRUE(has(line_with(c.log, "1 triangle skipped"), "the rest is closed and is used")) << c.log;
    }
}

TEST(MeshRepair, SelfIntersectingPolyhedronStaysAnErrorWhereOpenscadHasNoValidSolid) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    // Two overlapping tetrahedra in one polyhedron (a bow-tie of solids).
    const std::string bow =
        "polyhedron(points=[[0,0,0],[10,0,0],[0,10,0],[0,0,10],[2,2,2],[12,2,2],[2,12,2],[2,2,12]], "
        "faces=[[0,1,2],[0,3,1],[0,2,3],[1,3,2],[4,5,6],[4,7,5],[4,6,7],[5,7,6]]);";
    // Union: openscad returns the bow-tie's faces as they are, the second tetrahedron inward (the
    // signed volume cancels), and the cube is lost.
    const Export u = openscad_run(dir, "union() { " + bow + " translate([30,0,0]) cube(10); }", "bow_union");
    ASSERT_EQ(u.rc, 0) << u.log;
    EXPECT_LT(std::fabs(test::scad::volume(u.mesh)), 1000) << "openscad now keeps the cube: revisit the error";
    // Difference: a CGAL assertion, and the subtrahend is dropped.
    const Export d = openscad_run(dir, "difference() { translate([-2,-2,-2]) cube(20); " + bow + " }", "bow_difference");
    ASSERT_EQ(d.rc, 0) << d.log;
    EXPECT_TRUE(has(d.log, "CGAL error in CGALUtils::applyBinaryOperator difference")) << d.log;
    EXPECT_NEAR(test::scad::volume(d.mesh), 8000, 1e-6);
    for (const char* name : {"bow_union", "bow_difference"}) {
        const Export c = csgray_run(dir, name);
        EXPECT_NE(c.rc, 0) << c.log;
        EXPECT_TRUE(located(c.log, "the leaf's surface intersects itself (OpenSCAD's render gives no valid solid for it either", dir.file(std::string(name) + ".scad"), false));
        EXPECT_FALSE(test::read_file(dir.file(std::string(name) + "_csgray.stl")).size() > 0) << "no partial file";
    }
}

// Per pixel as well: compare's mesh column (csgray's exact mesh) agrees with openscad's own STL
// on the repaired models (a lone cube beside a left-out polyhedron; a cube kept after skipping
// clashing triangles).
TEST(MeshRepair, CompareAgreesWithOpenscadOnRepairedModels) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string models[] = {
        "cube(10);\ntranslate([20,0,0]) " + polyhedron(kCorners, kOpenCubeFaces),
        "difference() { " + polyhedron(kCorners, "[[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2],[7,4,0,3],[0,1,1],[4,5,6,6]]") +
            " translate([5,5,5]) cube(10); }",
    };
    int k = 0;
    for (const std::string& scad : models) {
        SCOPED_TRACE(scad);
        const std::string in = dir.file("m" + std::to_string(k) + ".scad");
        test::write_file(in, scad + "\n");
        std::string log;
        const int rc = test::run_command(test::csgray_binary() + " compare " + in + " --renderers mesh,openscad --size 120x90 --no-cache --report " +
                                             dir.file("report" + std::to_string(k++)) + " 2>&1",
                                         &log);
        EXPECT_EQ(rc, 0) << log;
        EXPECT_TRUE(has(log, "agree: 1/1 pairs within tolerance")) << log;
    }
}

}  // namespace
}  // namespace csgray
