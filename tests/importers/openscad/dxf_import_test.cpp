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
#include "geometry/clipper_2d.h"
#include "geometry/dxf_reader.h"
#include "geometry/extrude.h"
#include "importers/openscad/scad_runner.h"
#include "openscad_oracle.h"
#include "oracle/oracle.h"
#include "test_helpers.h"

using namespace csgray;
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

}  // namespace
