// import() of a DXF evaluated inside csgray (geometry/dxf_reader.h), judged against the real
// openscad 2021.01: the outlines of hand-written DXFs of every entity kind it reads, and of the
// layers OpenSCAD's own examples import, have the points of openscad's linear_extrude of the same
// import (its binary STL); the examples that import DXFs load with no openscad process beyond the
// .csg export and trace to the depths of openscad's own mesh; malformed files give OpenSCAD's
// warnings and its geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/flatten.h"
#include "core/tree.h"
#include "ground_truth/mesh_boolean.h"
#include "geometry/clipper_2d.h"
#include "geometry/dxf_reader.h"
#include "geometry/extrude.h"
#include "importers/openscad/scad_runner.h"
#include "openscad_oracle.h"
#include "oracle/oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::openscad;
namespace scad = csgray::test::scad;

namespace {

const char* kExamples = "/usr/share/openscad/examples/Old/";

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
std::string group(int code, const std::string& value) { return std::to_string(code) + "\n" + value + "\n"; }
std::string line(double x1, double y1, double x2, double y2, const std::string& layer = "0") {
    return group(0, "LINE") + group(8, layer) + group(10, num(x1)) + group(20, num(y1)) + group(11, num(x2)) +
           group(21, num(y2));
}
std::string lwpolyline(const std::vector<std::pair<double, double>>& pts, bool closed, const std::string& layer = "0") {
    std::string s = group(0, "LWPOLYLINE") + group(8, layer) + group(90, std::to_string(pts.size())) +
                    group(70, closed ? "1" : "0");
    for (auto [x, y] : pts) s += group(10, num(x)) + group(20, num(y));
    return s;
}
std::string circle(double cx, double cy, double r, const std::string& layer = "0") {
    return group(0, "CIRCLE") + group(8, layer) + group(10, num(cx)) + group(20, num(cy)) + group(40, num(r));
}
std::string arc(double cx, double cy, double r, double a0, double a1) {
    return group(0, "ARC") + group(8, "0") + group(10, num(cx)) + group(20, num(cy)) + group(40, num(r)) +
           group(50, num(a0)) + group(51, num(a1));
}
std::string ellipse(double cx, double cy, double mx, double my, double ratio, double s, double e) {
    return group(0, "ELLIPSE") + group(8, "0") + group(10, num(cx)) + group(20, num(cy)) + group(11, num(mx)) +
           group(21, num(my)) + group(40, num(ratio)) + group(41, num(s)) + group(42, num(e));
}
std::string entities(const std::string& body) { return group(0, "SECTION") + group(2, "ENTITIES") + body + group(0, "ENDSEC"); }
std::string dxf(const std::string& sections) { return sections + group(0, "EOF"); }

struct DxfCase {
    const char* name;
    std::string text;
    std::string args;  // import()'s other arguments, as OpenSCAD takes them
    geometry::DxfOptions options;
};

geometry::DxfOptions opts(std::string layer = "", double ox = 0, double oy = 0, double scale = 1, double fn = 0) {
    geometry::DxfOptions o;
    o.layer = std::move(layer);
    o.origin_x = ox, o.origin_y = oy, o.scale = scale, o.fn = fn;
    return o;
}

std::vector<DxfCase> dxf_cases() {
    const std::string block = group(0, "SECTION") + group(2, "BLOCKS") + group(0, "BLOCK") + group(2, "TRI") +
                              line(0, 0, 4, 0) + line(4, 0, 0, 3) + line(0, 3, 0, 0) + group(0, "ENDBLK") +
                              group(0, "ENDSEC");
    const std::string insert = group(0, "INSERT") + group(8, "0") + group(2, "TRI") + group(10, "10") + group(20, "5") +
                               group(41, "2") + group(42, "0.5") + group(50, "30");
    return {
        {"lines_with_hole",
         dxf(entities(line(0, 0, 10, 0) + line(10, 0, 10, 8) + line(0, 8, 10, 8) + line(0, 0, 0, 8) + line(2, 2, 5, 2) +
                      line(5, 2, 3, 6) + line(3, 6, 2, 2))),
         "", opts()},
        {"lwpolylines_closed_and_open",
         dxf(entities(lwpolyline({{0, 0}, {6, 0}, {6, 4}, {0, 4}}, true) +
                      lwpolyline({{10, 0}, {15, 1}, {14, 5}, {11, 4}}, false))),
         "", opts()},
        {"circles_and_arc",
         dxf(entities(circle(0, 0, 5) + circle(20, 0, 3) + arc(40, 0, 4, 90, 270) + line(40, -4, 40, 4))), "$fn = 0, $fa = 12, $fs = 2",
         opts()},
        {"circle_fn_7", dxf(entities(circle(1, 2, 5) + arc(20, 0, 4, 300, 60) + line(20 + 4 * 0.5, -4 * std::sqrt(3) / 2, 20 + 4 * 0.5, 4 * std::sqrt(3) / 2))),
         "$fn = 7", opts("", 0, 0, 1, 7)},
        {"ellipses",
         dxf(entities(ellipse(0, 0, 6, 2, 0.5, 0, 2 * M_PI) + ellipse(20, 0, 0, 5, 0.4, 0, M_PI) + line(20, 5, 20, -5))), "",
         opts()},
        {"block_insert", dxf(block + entities(insert + line(-5, -5, -1, -5) + line(-1, -5, -3, -1) + line(-3, -1, -5, -5))), "",
         opts()},
        {"layer_origin_scale",
         dxf(entities(line(0, 0, 4, 0, "A") + line(4, 0, 0, 4, "A") + line(0, 4, 0, 0, "A") + circle(10, 10, 2, "B") +
                      lwpolyline({{20, 0}, {24, 0}, {24, 3}}, true, "B"))),
         "layer = \"B\", origin = [1, 2], scale = 3", opts("B", 1, 2, 3)},
        // Ends within the 2^-10 grid are one point; a chain left open is closed.
        {"near_ends_joined",
         dxf(entities(line(0, 0, 10, 0.0003) + line(10.0004, 0, 10, 10) + line(10, 10.0002, 0, 10) + line(0, 10, 0.0001, 0.0004) +
                      line(20, 0, 25, 0) + line(25, 0, 22, 6))),
         "", opts()},
    };
}

// Ours: the reader's outlines, sanitized (as every import is) and extruded 1 mm high.
std::vector<Vec3> our_points(const std::string& path, const geometry::DxfOptions& o, Diagnostics* warnings = nullptr) {
    geometry::Polygon2d p;
    const Status st = geometry::read_dxf_file(path, o, p, warnings);
    EXPECT_TRUE(st.ok) << st.to_string();
    geometry::LinearExtrude e;
    e.height = 1;
    TriangleMesh m;
    EXPECT_TRUE(geometry::linear_extrude_mesh(geometry::sanitize_2d(p), e, m).ok);
    return m.vertices;
}

// openscad's: the same import extruded by openscad.
std::vector<Vec3> openscad_points(const test::TempDir& dir, const std::string& dxf_path, const std::string& args,
                                  const std::string& name) {
    const std::string scad = "linear_extrude(height = 1) import(file = \"" + dxf_path + "\"" +
                             (args.empty() ? "" : ", " + args) + ");";
    return scad::openscad_mesh(dir, scad, name).vertices;
}

void PrintTo(const DxfCase& c, std::ostream* os) { *os << c.name; }

class DxfEntityTest : public testing::TestWithParam<DxfCase> {};

TEST_P(DxfEntityTest, OutlinesHaveOpenscadsPoints) {
    CSGRAY_REQUIRE_OPENSCAD();
    const DxfCase& c = GetParam();
    test::TempDir dir;
    const std::string path = dir.file(std::string(c.name) + ".dxf");
    test::write_file(path, c.text);
    Diagnostics warnings;
    const std::vector<Vec3> ours = our_points(path, c.options, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings[0].to_string();
    const std::vector<Vec3> theirs = openscad_points(dir, path, c.args, c.name);
    ASSERT_FALSE(theirs.empty());
    EXPECT_TRUE(scad::same_point_set(ours, theirs));
}

INSTANTIATE_TEST_SUITE_P(Entities, DxfEntityTest, testing::ValuesIn(dxf_cases()),
                         [](const testing::TestParamInfo<DxfCase>& info) { return std::string(info.param.name); });

// Every layer OpenSCAD's examples import, with their origin and scale.
struct ExampleLayer {
    const char* name;
    const char* file;
    const char* layer;
    double ox, oy, scale;
};
const ExampleLayer kExampleLayers[] = {
    {"e007_cutout1", "example007.dxf", "cutout1", 0, 0, 1}, {"e007_cutout2", "example007.dxf", "cutout2", 0, 0, 1},
    {"e007_dorn", "example007.dxf", "dorn", 0, 0, 1},       {"e008_G", "example008.dxf", "G", 0, 0, 1},
    {"e008_E", "example008.dxf", "E", 0, 0, 1},             {"e008_B", "example008.dxf", "B", 0, 0, 1},
    {"e008_X", "example008.dxf", "X", 0, 0, 1},             {"e009_body", "example009.dxf", "body", 0, 0, 1},
    {"e009_plate", "example009.dxf", "plate", 0, 0, 1},     {"e009_fan_top", "example009.dxf", "fan_top", 0, 0, 1},
    {"e009_fan_side", "example009.dxf", "fan_side", 0, -40, 1},
    {"e013_all_layers_blocks", "example013.dxf", "", 0, 0, 1},
    {"e015_body_scaled", "example009.dxf", "body", 0, 0, 2},
};

void PrintTo(const ExampleLayer& e, std::ostream* os) { *os << e.name; }

class DxfExampleLayerTest : public testing::TestWithParam<ExampleLayer> {};

TEST_P(DxfExampleLayerTest, OutlinesHaveOpenscadsPoints) {
    CSGRAY_REQUIRE_OPENSCAD();
    const ExampleLayer& e = GetParam();
    const std::string path = std::string(kExamples) + e.file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing";
    test::TempDir dir;
    const std::vector<Vec3> ours = our_points(path, opts(e.layer, e.ox, e.oy, e.scale));
    const std::string args = "layer = \"" + std::string(e.layer) + "\", origin = [" + num(e.ox) + ", " + num(e.oy) +
                             "], scale = " + num(e.scale);
    const std::vector<Vec3> theirs = openscad_points(dir, path, args, e.name);
    ASSERT_FALSE(theirs.empty());
    EXPECT_TRUE(scad::same_point_set(ours, theirs));
}

INSTANTIATE_TEST_SUITE_P(ShippedDxfs, DxfExampleLayerTest, testing::ValuesIn(kExampleLayers),
                         [](const testing::TestParamInfo<ExampleLayer>& info) { return std::string(info.param.name); });

// The model read as the pipeline reads it, faceted, with CGAL for 3D booleans below mesh nodes:
// no openscad process beyond the .csg export, and every facet-interior pixel (it and its 8
// neighbours hit one primitive with one normal; at facet edges a float corner of openscad's STL
// may move the hit) at the depth of openscad's own mesh of the whole model, within 2e-6 of its size.
void expect_in_process_and_openscads_depths(const std::string& path) {
    SCOPED_TRACE(path);
    ScadOptions options;
    options.fidelity = Fidelity::Faceted;
    SubtreeEvaluationStats stats;
    options.subtree_stats = &stats;
    options.mesh_boolean = ground_truth::mesh_boolean;
    Tree ours;
    const Status st = read_scad_file(path, ours, nullptr, options);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_GT(stats.in_process + stats.reused, 0u);
    EXPECT_EQ(stats.by_openscad, 0u) << stats.first_fallback;
    EXPECT_EQ(stats.openscad_runs, 0u);
    test::TempDir dir;
    TriangleMesh theirs = scad::openscad_file_mesh(dir, path, "whole");
    ASSERT_FALSE(theirs.triangles.empty());
    Tree whole;
    whole.meshes.push_back(std::move(theirs));
    Primitive leaf;
    leaf.kind = PrimitiveKind::Mesh;
    leaf.shape = 0;
    whole.root = whole.add_leaf(leaf);
    const FlatScene a = flatten(ours), b = flatten(whole);
    const double size = b.bounds.diagonal(), tol = 2e-6 * size;
    const int width = 96;
    for (Vec3 d : {Vec3{-1, -0.7, -0.5}, Vec3{0.3, 1, -0.8}}) {
        const std::vector<Ray> rays = scad::grid_rays(b.bounds, d, width);
        std::vector<RayHit> ha(rays.size());
        for (size_t k = 0; k < rays.size(); ++k) ha[k] = oracle_trace(a, rays[k]);
        int mismatched = 0;
        const int compared = scad::for_each_facet_interior_pixel(ha, width, [&](size_t k) {
            const RayHit hb = oracle_trace(b, rays[k]);
            if (!hb.hit() || std::fabs(hb.t - ha[k].t) > tol) ++mismatched;
        });
        EXPECT_GT(compared, 100);
        EXPECT_EQ(mismatched, 0) << "of " << compared;
    }
}

// OpenSCAD's examples that import DXFs, one test each (openscad's CGAL export of the whole
// model is most of the time; example009's about 3.5 s, CI can afford it). example015 is 2D: its
// shape is extruded below.
class DxfExampleTest : public testing::TestWithParam<const char*> {};

TEST_P(DxfExampleTest, LoadsInProcessAndTracesToOpenscadsMesh) {
    CSGRAY_REQUIRE_OPENSCAD();
    const std::string name = GetParam();
    const std::string path = std::string(kExamples) + name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing";
    expect_in_process_and_openscads_depths(path);
}

INSTANTIATE_TEST_SUITE_P(ShippedExamples, DxfExampleTest,
                         testing::Values("example007.scad", "example008.scad", "example009.scad", "example013.scad"),
                         [](const testing::TestParamInfo<const char*>& info) { return test::parameter_name(info.param); });

// example015's shape (a DXF layer scaled by 2 among 2D booleans), and the deprecated file = of
// both extrusions (linear_extrude reads the DXF at its top's x scale).
TEST(DxfImport, Example015ShapeAndExtrusionFilesTraceToOpenscadsMesh) {
    CSGRAY_REQUIRE_OPENSCAD();
    const std::string e9 = std::string(kExamples) + "example009.dxf", e7 = std::string(kExamples) + "example007.dxf";
    if (!std::filesystem::exists(e9) || !std::filesystem::exists(e7)) GTEST_SKIP() << "the examples' DXFs are missing";
    test::TempDir dir;
    const std::string path = dir.file("files.scad");
    test::write_file(path, "use <" + std::string(kExamples) + "example015.scad>\nlinear_extrude(5) shape();\n"
                           "translate([0, 0, 10]) linear_extrude(file = \"" + e7 + "\", layer = \"cutout1\", height = 10, scale = 0.5);\n"
                           "translate([0, 0, 30]) rotate_extrude(file = \"" + e7 + "\", layer = \"dorn\", origin = [0, 0], $fn = 20);\n");
    expect_in_process_and_openscads_depths(path);
}

// openscad's points of `scad` (3D) and its log.
std::vector<Vec3> openscad_points_and_log(const test::TempDir& dir, const std::string& scad, const std::string& name,
                                          std::string& log) {
    const std::string in = dir.file(name + ".scad"), stl = dir.file(name + ".stl");
    test::write_file(in, scad + "\n");
    const int rc = test::run_command("openscad --export-format binstl -o " + stl + " " + in + " 2>&1", &log);
    EXPECT_EQ(rc, 0) << log;
    TriangleMesh m;
    const Status st = read_stl_file(stl, m);
    EXPECT_TRUE(st.ok) << st.to_string();
    return m.vertices;
}

bool any_warning_has(const Diagnostics& d, const std::string& text, int line) {
    for (const Diagnostic& w : d)
        if (w.message.find(text) != std::string::npos && w.where.line == line) return true;
    return false;
}

// What OpenSCAD only warns about: the warning (with the file's line), and OpenSCAD's geometry,
// including how an entity lacking values runs on into the next one and how an unreadable group
// code ends the reading.
TEST(DxfReader, MalformedFilesWarnAsOpenscadAndKeepItsGeometry) {
    CSGRAY_REQUIRE_OPENSCAD();
    struct Malformed {
        const char* name;
        std::string text;
        const char* ours;    // in our warning
        int line;            // of the file, where our warning points
        const char* theirs;  // in openscad's log
    };
    const std::string tri = line(0, 0, 10, 0) + line(10, 0, 0, 10) + line(0, 10, 0, 0);  // 3 x 12 lines
    const std::string unsupported = group(0, "SPLINE") + group(8, "0") + group(10, "1") + group(20, "1") +
                                    group(0, "POLYLINE") + group(8, "0") + group(0, "VERTEX") + group(10, "1") +
                                    group(20, "2") + group(0, "SEQEND");
    const std::string broken_line = group(0, "LINE") + group(8, "0") + group(10, "abc") + group(20, "20") +
                                    group(11, "30") + group(21, "20");
    const std::vector<Malformed> cases = {
        // SECTION, ENTITIES: 4 lines; the triangle: 36; SPLINE's name on line 42.
        {"unsupported", dxf(entities(tri + unsupported)), "unsupported DXF entity 'SPLINE'", 42, "Unsupported DXF Entity 'SPLINE'"},
        // The value "abc" on line 46; the LINE it breaks (line 42) lacks a point and runs on into
        // the next, which then draws from its own second value.
        {"illegal_value", dxf(entities(tri + broken_line + line(20, 0, 30, 0) + line(30, 0, 25, 8) + line(25, 8, 20, 0))),
         "illegal value 'abc'", 46, "Illegal value"},
        {"run_on", dxf(entities(tri + broken_line + line(20, 0, 30, 0) + line(30, 0, 25, 8) + line(25, 8, 20, 0))),
         "not enough values for LINE", 42, "Not enough input values"},
        // The group code on line 43 (after ENDSEC) is no number: the rest is not read.
        {"illegal_id", entities(tri) + "abc\nLINE\n" + line(20, 0, 30, 0) + group(0, "EOF"), "illegal group code 'abc'", 43,
         "Illegal ID"},
    };
    for (const Malformed& c : cases) {
        SCOPED_TRACE(c.name);
        test::TempDir dir;
        const std::string path = dir.file(std::string(c.name) + ".dxf");
        test::write_file(path, c.text);
        Diagnostics warnings;
        const std::vector<Vec3> ours = our_points(path, opts(), &warnings);
        EXPECT_TRUE(any_warning_has(warnings, c.ours, c.line)) << (warnings.empty() ? "none" : warnings[0].to_string());
        for (const Diagnostic& w : warnings) EXPECT_EQ(w.where.file, path);
        std::string log;
        const std::vector<Vec3> theirs =
            openscad_points_and_log(dir, "linear_extrude(height = 1) import(\"" + path + "\");", c.name, log);
        EXPECT_NE(log.find(c.theirs), std::string::npos) << log;
        EXPECT_TRUE(scad::same_point_set(ours, theirs));
    }
}

// What OpenSCAD would loop on or read as garbage is an error naming the file and line; a file
// that cannot be read names the file. Nothing is left half made.
TEST(DxfReader, BadInputIsAnErrorNamingFileAndLine) {
    geometry::Polygon2d p;
    Status st = geometry::parse_dxf(dxf(entities(line(0, 0, 1e300, 0))), "far.dxf", opts(), p);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, "far.dxf");
    EXPECT_EQ(st.where.line, 6);  // the LINE's name
    EXPECT_TRUE(p.empty());
    st = geometry::parse_dxf(dxf(entities(arc(0, 0, 1, 1e300, 0))), "spin.dxf", opts(), p);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.line, 6);
    // Angles so large that adding 360 leaves the end angle as it is: OpenSCAD's unwrap loop
    // would never end; the reader returns (the test finishing shows it) with an error.
    for (const std::string& e : {arc(0, 0, 1, 1e20, 99999999999999983616.0),
                                 ellipse(0, 0, 1, 0, 0.5, 1e20, 99999999999999983616.0)}) {
        st = geometry::parse_dxf(dxf(entities(e)), "huge.dxf", opts(), p);
        EXPECT_FALSE(st.ok);
        EXPECT_EQ(st.where.file, "huge.dxf");
        EXPECT_EQ(st.where.line, 6);
        EXPECT_TRUE(p.empty());
    }
    // A zero major axis: a clear error rather than NaN points.
    st = geometry::parse_dxf(dxf(entities(ellipse(0, 0, 0, 0, 0.5, 0, 1))), "flat.dxf", opts(), p);
    EXPECT_FALSE(st.ok);
    EXPECT_EQ(st.where.line, 6);
    EXPECT_NE(st.message.find("major axis"), std::string::npos) << st.message;
    geometry::DxfOptions many = opts("", 0, 0, 1, 1e8);
    many.limits.mesh_triangles = 1000;
    st = geometry::parse_dxf(dxf(entities(circle(0, 0, 1))), "fine.dxf", many, p);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("limit"), std::string::npos) << st.message;
    st = geometry::read_dxf_file("/nonexistent/none.dxf", opts(), p);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("none.dxf"), std::string::npos) << st.to_string();
    // Empty and truncated text: nothing, no error.
    EXPECT_TRUE(geometry::parse_dxf("", "e.dxf", opts(), p).ok);
    EXPECT_TRUE(p.empty());
    EXPECT_TRUE(geometry::parse_dxf("0\nSECTION\n2\nENTITIES\n0\nLINE\n10\n", "t.dxf", opts(), p).ok);
}

// Joining stays near linear where every line meets one point: a star of 20000 LINEs from the
// origin (quadratic or worse scans took minutes) finishes, with the paths OpenSCAD's joining
// makes of it: the first line with an open end (by index) is walked from that end through the
// origin into the next enabled line there, so line pairs (2m, 2m+1) become the open paths
// b(2m) -> origin -> b(2m+1), each written last point first; the ends snap to the 2^-10 grid.
TEST(DxfReader, StarOfManyLinesJoinsInPairs) {
    constexpr int kLines = 20000;
    constexpr double kR = 1000, kGrid = 0.0009765625;
    std::vector<geometry::Vec2> tips;
    std::string body;
    for (int i = 0; i < kLines; ++i) {
        const double a = 2 * M_PI * i / kLines;
        const std::string x = num(kR * std::cos(a)), y = num(kR * std::sin(a));
        body += line(0, 0, std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr));
        const double px = std::strtod(x.c_str(), nullptr), py = std::strtod(y.c_str(), nullptr);
        tips.push_back({double(int64_t(std::round(px / kGrid))) * kGrid, double(int64_t(std::round(py / kGrid))) * kGrid});
    }
    geometry::Polygon2d p;
    const Status st = geometry::parse_dxf(dxf(entities(body)), "star.dxf", opts(), p);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(p.outlines.size(), size_t(kLines / 2));
    for (int m = 0; m < kLines / 2; ++m) {
        const auto& o = p.outlines[size_t(m)].points;
        ASSERT_EQ(o.size(), 3u) << m;
        EXPECT_EQ(o[0].x, tips[size_t(2 * m + 1)].x) << m;
        EXPECT_EQ(o[0].y, tips[size_t(2 * m + 1)].y) << m;
        EXPECT_EQ(o[1].x, 0.0) << m;
        EXPECT_EQ(o[1].y, 0.0) << m;
        EXPECT_EQ(o[2].x, tips[size_t(2 * m)].x) << m;
        EXPECT_EQ(o[2].y, tips[size_t(2 * m)].y) << m;
    }
}

// The load runs one openscad process, the .csg export: the CLI's note counts none beyond it.
TEST(DxfImport, CliLoadRunsNoOpenscadBeyondTheExport) {
    CSGRAY_REQUIRE_OPENSCAD();
    const std::string path = std::string(kExamples) + "example007.scad";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing";
    test::TempDir dir;
    std::string out;
    const int rc = test::run_command(test::csgray_binary() + " render " + path + " --size 64x48 --no-cache -o " +
                                         dir.file("e7.png") + " 2>&1",
                                     &out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("5 evaluated by csgray, 0 by openscad (0 process(es) run)"), std::string::npos) << out;
}

// Public drawings by other programs (tests/corpus/dxf/SOURCES.md): the same points as openscad's.
class DxfPublicTest : public testing::TestWithParam<const char*> {};

TEST_P(DxfPublicTest, OutlinesHaveOpenscadsPoints) {
    CSGRAY_REQUIRE_OPENSCAD();
    const std::string path = test::source_path(std::string("tests/corpus/dxf/") + GetParam() + ".dxf");
    test::TempDir dir;
    const std::vector<Vec3> ours = our_points(path, opts());
    const std::vector<Vec3> theirs = openscad_points(dir, path, "", GetParam());
    ASSERT_FALSE(theirs.empty());
    EXPECT_TRUE(scad::same_point_set(ours, theirs));
}

INSTANTIATE_TEST_SUITE_P(Corpus, DxfPublicTest,
                         testing::Values("arrayed-holes", "blocks1", "blocks2", "circlesellipsesarcs", "dimensions",
                                         "ellipticalarcs", "ellipticalarcs2", "issue42", "lwpolylines", "openscad_export",
                                         "supported_entities"),
                         [](const testing::TestParamInfo<const char*>& info) { return test::parameter_name(info.param); });

}  // namespace
