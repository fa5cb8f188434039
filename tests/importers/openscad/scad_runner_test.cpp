// .scad input through the real openscad (scad_runner), and the STL reader it uses for the
// subtrees csgray has no exact shape for. Tests that need openscad skip when it is not installed
// (tools/bootstrap.sh installs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/flatten.h"
#include "core/tree.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"
#include "importers/openscad/stl_reader.h"
#include "oracle/oracle.h"
#include "gpu_renderer/gpu_test_support.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::openscad;

namespace {

namespace fs = std::filesystem;

#define REQUIRE_OPENSCAD() CSGRAY_REQUIRE_OPENSCAD()

void write(const std::string& path, const std::string& text) { test::write_file(path, text); }

// The oracle's first hits of both trees agree on rays through their common bounds, within
// rel_tol of the model's size: meshes come from binary STL, whose float corners are rounded
// relative to the coordinates (about 5e-7 at x = 4), not to the ray's t.
void expect_same_depths(const Tree& a, const Tree& b, double rel_tol, int rays = 200) {
    FlatScene sa = flatten(a), sb = flatten(b);
    ASSERT_FALSE(sa.empty());
    ASSERT_FALSE(sb.empty());
    const double size = length(sa.bounds.max - sa.bounds.min);
    int hits = 0;
    for (const Ray& r : test::random_rays(7, sa.bounds, rays)) {
        RayHit ha = oracle_trace(sa, r), hb = oracle_trace(sb, r);
        ASSERT_EQ(ha.hit(), hb.hit()) << test::describe(r, ha, hb);
        if (!ha.hit()) continue;
        ++hits;
        EXPECT_LE(std::fabs(ha.t - hb.t), rel_tol * std::max({1.0, size, std::fabs(hb.t)})) << test::describe(r, ha, hb);
    }
    EXPECT_GT(hits, rays / 10);
}

TEST(StlReader, WeldsAsciiCornersAndOrientsOutward) {
    // A unit tetrahedron written inward (clockwise from outside), corners repeated per facet.
    const char* corners[4][3] = {{"0 0 0", "1 0 0", "0 1 0"},
                                 {"0 0 0", "0 0 1", "1 0 0"},
                                 {"0 0 0", "0 1 0", "0 0 1"},
                                 {"1 0 0", "0 0 1", "0 1 0"}};
    std::string text = "solid t\n";
    for (auto& f : corners) {
        text += " facet normal 0 0 0\n  outer loop\n";
        for (const char* v : f) text += std::string("   vertex ") + v + "\n";
        text += "  endloop\n endfacet\n";
    }
    text += "endsolid t\n";
    TriangleMesh m;
    Status st = parse_stl(text, "t.stl", m);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(m.vertices.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 4u);
    double six_volume = 0;
    for (const auto& t : m.triangles) six_volume += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
    EXPECT_NEAR(six_volume, 1.0, 1e-12);  // outward: positive volume
}

TEST(StlReader, ReadsBinaryAndReportsTruncation) {
    std::string data(80, ' ');
    uint32_t n = 4;
    data.append(reinterpret_cast<const char*>(&n), 4);
    const float tet[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                                {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    for (auto& f : tet) {
        float normal[3] = {0, 0, 0};
        data.append(reinterpret_cast<const char*>(normal), 12);
        data.append(reinterpret_cast<const char*>(f), 36);
        data.append(2, '\0');
    }
    TriangleMesh m;
    ASSERT_TRUE(parse_stl(data, "b.stl", m).ok);
    EXPECT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.triangles.size(), 4u);
    Status st = parse_stl(data.substr(0, data.size() - 10), "b.stl", m);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("b.stl"), std::string::npos);
}

TEST(ScadRunner, MissingOpenscadSaysHowToInstall) {
    test::TempDir dir;
    write(dir.file("a.scad"), "cube(1);\n");
    Tree t;
    ScadOptions o;
    o.openscad = "/nonexistent/openscad";
    Status st = read_scad_file(dir.file("a.scad"), t, nullptr, o);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("apt-get install openscad"), std::string::npos) << st.to_string();
    EXPECT_NE(st.to_string().find("a.scad"), std::string::npos) << st.to_string();

    std::string out;
    EXPECT_NE(test::run_command(test::csgray_binary() + " render " + dir.file("a.scad") +
                                    " --openscad /nonexistent -o " + dir.file("a.png"), &out), 0);
    EXPECT_NE(out.find("apt-get install openscad"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir.file("a.png")));
}

TEST(ScadRunner, AHangingOpenscadIsStoppedAfterTheTimeout) {
    test::TempDir dir;
    write(dir.file("a.scad"), "cube(1);\n");
    write(dir.file("slow"), "#!/bin/sh\nexec sleep 30\n");  // exec: the kill reaches the sleeper itself
    fs::permissions(dir.file("slow"), fs::perms::owner_all);
    ScadOptions o;
    o.openscad = dir.file("slow");
    o.timeout_seconds = 1;
    Tree t;
    const auto start = std::chrono::steady_clock::now();
    Status st = read_scad_file(dir.file("a.scad"), t, nullptr, o);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("did not finish within 1 s"), std::string::npos) << st.to_string();
}

TEST(ScadRunner, ABadDefinitionIsNotBlamedOnALineOfTheFile) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("d.scad"), "cube(a);\n");
    ScadOptions o;
    o.defines = {"a=["};
    Tree t;
    Status st = read_scad_file(dir.file("d.scad"), t, nullptr, o);
    ASSERT_FALSE(st.ok);
    EXPECT_EQ(st.where.line, 0) << st.to_string();
    EXPECT_NE(st.message.find("-D"), std::string::npos) << st.to_string();
}

TEST(ScadRunner, ModulesAndLoopsMatchTheHandWrittenCsg) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("m.scad"),
          "module post(h) { cylinder(r = 0.5, h = h, $fn = 16); }\n"
          "for (i = [0:3]) translate([2 * i, 0, 0]) post(i + 1);\n"
          "difference() { translate([0, 3, 0]) cube(size); sphere(r = 1.5, $fn = 24); }\n");
    std::string csg;
    for (int i = 0; i < 4; ++i)
        csg += "multmatrix([[1,0,0," + std::to_string(2 * i) + "],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) "
               "cylinder($fn = 16, $fa = 12, $fs = 2, h = " + std::to_string(i + 1) +
               ", r1 = 0.5, r2 = 0.5, center = false);\n";
    csg += "difference() { multmatrix([[1,0,0,0],[0,1,0,3],[0,0,1,0],[0,0,0,1]]) cube(size = [2, 2, 2]);"
           " sphere($fn = 24, $fa = 12, $fs = 2, r = 1.5); }\n";
    Tree from_scad, by_hand;
    Diagnostics warnings;
    ScadOptions o;
    o.defines = {"size=2"};
    Status st = read_scad_file(dir.file("m.scad"), from_scad, &warnings, o);
    ASSERT_TRUE(st.ok) << st.to_string();
    for (const Diagnostic& w : warnings) ADD_FAILURE() << "unexpected warning: " << w.to_string();
    ASSERT_TRUE(parse_csg(csg, "hand.csg", by_hand).ok);
    EXPECT_EQ(from_scad.primitives.size(), by_hand.primitives.size());
    EXPECT_EQ(from_scad.primitives.size(), 6u);
    // Provenance can only name the export's line (see scad_runner.h).
    EXPECT_NE(from_scad.primitives[0].where.file.find("m.scad (exported .csg)"), std::string::npos);
    expect_same_depths(from_scad, by_hand, 1e-9);
}

TEST(ScadRunner, SyntaxErrorNamesTheScadFileAndLine) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("bad.scad"), "cube(1);\ncube(2)\nfoo(;\n");
    Tree t;
    Status st = read_scad_file(dir.file("bad.scad"), t);
    ASSERT_FALSE(st.ok);
    EXPECT_EQ(st.where.file, dir.file("bad.scad"));
    EXPECT_EQ(st.where.line, 3) << st.to_string();
    EXPECT_NE(st.message.find("syntax error"), std::string::npos) << st.to_string();
}

TEST(ScadRunner, WarningsAreRelayedWithTheirLine) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("w.scad"), "cube(1);\ncube(undefined_size);\n");
    Tree t;
    Diagnostics warnings;
    ASSERT_TRUE(read_scad_file(dir.file("w.scad"), t, &warnings).ok);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].where.file, dir.file("w.scad"));
    EXPECT_EQ(warnings[0].where.line, 2);
    EXPECT_NE(warnings[0].message.find("undefined_size"), std::string::npos);
}

TEST(ScadRunner, HullAndExtrudeBecomeMeshLeavesLikeOpenscadsOwnMesh) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    // Disjoint parts, so that OpenSCAD's union of the whole model has exactly their surfaces.
    const std::string model =
        "color(\"red\") hull() { cube(1); translate([3, 0, 0]) sphere(1, $fn = 12); }\n"
        "translate([0, 5, 0]) rotate([0, 0, 30]) linear_extrude(height = 2, twist = 45, slices = 4)"
        " square([2, 1]);\n";
    write(dir.file("h.scad"), model);
    Tree t;
    Diagnostics warnings;
    Status st = read_scad_file(dir.file("h.scad"), t, &warnings);
    ASSERT_TRUE(st.ok) << st.to_string();
    ASSERT_EQ(t.primitives.size(), 2u);
    for (const Primitive& p : t.primitives) EXPECT_EQ(p.kind, PrimitiveKind::Mesh);
    EXPECT_TRUE(t.primitives[0].has_color);
    EXPECT_FLOAT_EQ(t.primitives[0].color.r, 1.f);
    EXPECT_NE(t.primitives[0].input_index, t.primitives[1].input_index);

    ASSERT_EQ(test::run_command("openscad --export-format binstl -o " + dir.file("whole.stl") + " " + dir.file("h.scad")), 0);
    Tree whole;
    whole.meshes.emplace_back();
    st = read_stl_file(dir.file("whole.stl"), whole.meshes[0]);
    ASSERT_TRUE(st.ok) << st.to_string();
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = 0;
    whole.root = whole.add_leaf(p);
    expect_same_depths(t, whole, 1e-6);
}

TEST(ScadRunner, TheSameSubtreeIsEvaluatedOnce) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("c.scad"), "module h() hull() { cube(1); translate([2, 0, 0]) cube(1.5); }\n"
                              "h(); translate([0, 5, 0]) h(); translate([0, 10, 0]) h();\n");
    const ScadCacheStats before = scad_cache_stats();
    Tree t;
    ASSERT_TRUE(read_scad_file(dir.file("c.scad"), t).ok);
    const ScadCacheStats after = scad_cache_stats();
    EXPECT_EQ(t.primitives.size(), 3u);
    EXPECT_LE(after.evaluated - before.evaluated, 1u);
    EXPECT_EQ((after.evaluated - before.evaluated) + (after.reused - before.reused), 3u);
}

TEST(ScadRunner, TwoDimensionalModelsGiveAClearMessage) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("flat.scad"), "square(2);\n");
    Tree t;
    Status st = read_scad_file(dir.file("flat.scad"), t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("2D"), std::string::npos) << st.to_string();
    // A plain .csg is evaluated the same way, in csgray: hull() of a cube is the cube.
    Tree c;
    st = parse_csg("hull() { cube(1); }", "h.csg", c);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_NEAR(flatten(c).bounds.max.x, 1.0, 1e-12);
}

TEST(ScadRunner, TwoDimensionalBesideThreeDIsIgnoredWithAWarning) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    // OpenSCAD 2021.01 renders this cube and warns "Mixing 2D and 3D objects is not supported".
    write(dir.file("m.scad"), "cube(1);\ntranslate([3, 0, 0])\n  square(2); // beside\n");
    Tree t;
    Diagnostics warnings;
    Status st = read_scad_file(dir.file("m.scad"), t, &warnings);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(flatten(t).primitives.size(), 1u);
    auto it = std::find_if(warnings.begin(), warnings.end(),
                           [](const Diagnostic& w) { return w.message.find("2D") != std::string::npos; });
    ASSERT_NE(it, warnings.end());
    EXPECT_EQ(it->where.file, dir.file("m.scad")) << it->to_string();
    EXPECT_EQ(it->where.line, 3) << it->to_string();
    EXPECT_NE(it->message.find("'square'"), std::string::npos) << it->to_string();
    // Inside a 3D operation the 2D child is empty geometry, as in openscad: here the
    // intersection with it is empty, and the model gets no "all 2D" error.
    write(dir.file("i.scad"), "union() { cube(2); intersection() { cube(3); circle(1); } }\n");
    warnings.clear();
    st = read_scad_file(dir.file("i.scad"), t, &warnings);
    ASSERT_TRUE(st.ok) << st.to_string();
    EXPECT_EQ(flatten(t).primitives.size(), 1u);
    ASSERT_FALSE(warnings.empty());
    EXPECT_EQ(warnings.back().where.line, 1);
    // Two calls of the same 2D module: the warning names the candidate lines.
    write(dir.file("two.scad"), "cube(1);\nsquare(1);\ntranslate([5, 0, 0]) square(1);\n");
    warnings.clear();
    ASSERT_TRUE(read_scad_file(dir.file("two.scad"), t, &warnings).ok);
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.back().message.find("lines 2, 3"), std::string::npos) << warnings.back().to_string();
}

TEST(ScadRunner, OnlyTwoDimensionalObjectsIsAnErrorAtTheFirst) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("flat.scad"), "// a drawing\nsquare(2);\ntranslate([4, 0]) circle(1);\n");
    Tree t;
    Status st = read_scad_file(dir.file("flat.scad"), t);
    ASSERT_FALSE(st.ok);
    EXPECT_NE(st.message.find("makes 2D geometry"), std::string::npos) << st.to_string();
    EXPECT_EQ(st.where.line, 2) << st.to_string();
}

// An ASCII STL tetrahedron with its apex at x = `apex` (one digit, so the file's size never changes).
std::string tetrahedron_stl(int apex) {
    const std::string a = std::to_string(apex);
    auto facet = [](const std::string& p, const std::string& q, const std::string& r) {
        return "facet normal 0 0 0\nouter loop\nvertex " + p + "\nvertex " + q + "\nvertex " + r + "\nendloop\nendfacet\n";
    };
    const std::string o = "0 0 0", x = a + " 0 0", y = "0 1 0", z = "0 0 1";
    return "solid t\n" + facet(o, y, x) + facet(o, x, z) + facet(o, z, y) + facet(x, y, z) + "endsolid t\n";
}

TEST(ScadRunner, AChangedImportedFileIsEvaluatedAgain) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("part.stl"), tetrahedron_stl(1));
    write(dir.file("imp.scad"), "import(\"part.stl\");\n");
    auto apex_x = [&] {
        Tree t;
        Status st = read_scad_file(dir.file("imp.scad"), t);
        EXPECT_TRUE(st.ok) << st.to_string();
        FlatScene s = flatten(t);
        return s.empty() ? -1.0 : s.bounds.max.x;
    };
    EXPECT_NEAR(apex_x(), 1.0, 1e-3);
    const ScadCacheStats loaded = scad_cache_stats();
    EXPECT_NEAR(apex_x(), 1.0, 1e-3);  // unchanged: served from the cache
    EXPECT_EQ(scad_cache_stats().in_process, loaded.in_process);
    // Same size, and the modification time put back: openscad's own `timestamp` argument (whole
    // seconds of the time) cannot tell, only the content can.
    const auto when = fs::last_write_time(dir.file("part.stl"));
    write(dir.file("part.stl"), tetrahedron_stl(3));
    fs::last_write_time(dir.file("part.stl"), when);
    EXPECT_NEAR(apex_x(), 3.0, 1e-3);
    EXPECT_EQ(scad_cache_stats().in_process, loaded.in_process + 1);  // import() of an STL: csgray's own
}

// info and view take --openscad and -D like render (one shared option helper).
TEST(ScadCli, InfoAndViewPassDefinitionsAndTheProgram) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("row.scad"), "n = 1;\nfor (i = [0 : n - 1]) translate([2 * i, 0, 0]) cube(1);\n");
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " info " + dir.file("row.scad") + " -D n=4", &out), 0) << out;
    const size_t row = out.find("\ninput ");
    ASSERT_NE(row, std::string::npos) << out;
    EXPECT_EQ(std::atoi(out.c_str() + row + 7), 4) << out;  // the primitives column
    EXPECT_NE(test::run_command(test::csgray_binary() + " info " + dir.file("row.scad") +
                                    " --openscad /nonexistent/openscad",
                                &out),
              0);
    EXPECT_NE(out.find("/nonexistent/openscad"), std::string::npos) << out;
    EXPECT_NE(out.find("apt-get install openscad"), std::string::npos) << out;
    // view: the viewer reports what it loaded; it needs a GL context and an X server.
    if (!test::gpu_probe().ok || test::run_command("command -v xvfb-run") != 0)
        GTEST_SKIP() << "view needs xvfb-run and a GL context";
    std::string view_out;
    int rc = 0;
    for (int attempt = 0; attempt < 3; ++attempt) {
        rc = test::run_command("xvfb-run -n " + std::to_string(6100 + (getpid() * 7 + attempt * 131) % 2000) +
                                   " -s '-screen 0 640x480x24' " + test::csgray_binary() + " view " +
                                   dir.file("row.scad") + " -D n=3 --size 64x48 --frames 1",
                               &view_out);
        if (view_out.find("Xvfb failed to start") == std::string::npos) break;
    }
    EXPECT_EQ(rc, 0) << view_out;
    EXPECT_NE(view_out.find("3 primitives"), std::string::npos) << view_out;
    rc = test::run_command("xvfb-run -n " + std::to_string(6100 + (getpid() * 7 + 977) % 2000) +
                               " -s '-screen 0 640x480x24' " + test::csgray_binary() + " view " + dir.file("row.scad") +
                               " --openscad /nonexistent/openscad --size 64x48 --frames 1",
                           &view_out);
    EXPECT_NE(rc, 0);
    EXPECT_NE(view_out.find("/nonexistent/openscad"), std::string::npos) << view_out;
}

// convert takes them too: -D reaches openscad, so the converted .csg holds the defined count.
TEST(ScadCli, ConvertPassesDefinitionsAndTheProgram) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    write(dir.file("row.scad"), "n = 1;\nfor (i = [0 : n - 1]) translate([2 * i, 0, 0]) cube(1);\n");
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " convert " + dir.file("row.scad") + " " + dir.file("row.csg") +
                                    " -D n=5",
                                &out),
              0)
        << out;
    std::ifstream in(dir.file("row.csg"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t cubes = 0;
    for (size_t at = text.find("cube("); at != std::string::npos; at = text.find("cube(", at + 1)) ++cubes;
    EXPECT_EQ(cubes, 5u) << text;
    EXPECT_NE(test::run_command(test::csgray_binary() + " convert " + dir.file("row.scad") + " " + dir.file("b.csg") +
                                    " --openscad /nonexistent/openscad",
                                &out),
              0);
    EXPECT_NE(out.find("/nonexistent/openscad"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir.file("b.csg"))) << "a failed convert leaves no output";
}

// Every example OpenSCAD ships renders through the CLI, except the ones whose model is 2D.
const char* const kTwoDimensionalExamples[] = {
    "Advanced/module_recursion.scad", "Functions/list_comprehensions.scad", "Functions/polygon_areas.scad",
    "Functions/recursion.scad", "Old/example015.scad"};
const char* const kExamplesDir = "/usr/share/openscad/examples";

std::vector<std::string> shipped_examples() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& d : fs::directory_iterator(kExamplesDir, ec)) {
        if (!d.is_directory()) continue;
        for (const auto& e : fs::directory_iterator(d.path()))
            if (e.path().extension() == ".scad")
                names.push_back(d.path().filename().string() + "/" + e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    if (names.empty()) names.push_back("none");  // a placeholder that skips, so the suite exists
    return names;
}

class ScadExample : public testing::TestWithParam<std::string> {};

TEST_P(ScadExample, RendersThroughTheCli) {
    REQUIRE_OPENSCAD();
    if (GetParam() == "none") GTEST_SKIP() << "no examples in " << kExamplesDir;
    test::TempDir dir;
    std::string out;
    int rc = test::run_command(test::csgray_binary() + " render " + std::string(kExamplesDir) + "/" + GetParam() +
                                   " --size 64x48 -o " + dir.file("out.png"),
                               &out);
    bool two_d = std::find(std::begin(kTwoDimensionalExamples), std::end(kTwoDimensionalExamples), GetParam()) !=
                 std::end(kTwoDimensionalExamples);
    if (two_d) {
        EXPECT_NE(rc, 0);
        EXPECT_NE(out.find("makes 2D geometry"), std::string::npos) << out;
        EXPECT_FALSE(fs::exists(dir.file("out.png")));
    } else {
        EXPECT_EQ(rc, 0) << out;
        EXPECT_TRUE(fs::exists(dir.file("out.png")));
    }
}

INSTANTIATE_TEST_SUITE_P(ScadExamples, ScadExample, testing::ValuesIn(shipped_examples()),
                         [](const testing::TestParamInfo<std::string>& info) { return test::parameter_name(info.param); });

}  // namespace

// info --reload: the edited file is loaded in the same process, and only the subtree whose text
// changed is evaluated again (the note says how many came from the cache).
TEST(ScadCli, InfoReloadReusesUnchangedSubtrees) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string a = dir.file("a.scad"), b = dir.file("b.scad");
    write(a, "module post() hull() { cylinder(r = 1, h = 4, $fn = 12); translate([3, 0, 0]) sphere(1, $fn = 10); }\n"
             "module plate() linear_extrude(1) offset(r = 0.5, $fn = 8) square([6, 4]);\npost();\nplate();\n");
    write(b, "module post() hull() { cylinder(r = 1, h = 4, $fn = 12); translate([3, 0, 0]) sphere(1, $fn = 10); }\n"
             "module plate() linear_extrude(2) offset(r = 0.5, $fn = 8) square([6, 4]);\npost();\nplate();\n");
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " info " + a + " --reload " + b + " 2>&1", &out), 0) << out;
    EXPECT_NE(out.find("load: "), std::string::npos) << out;
    EXPECT_NE(out.find("reload " + b + ": "), std::string::npos) << out;
    // The second load's note: the hull came from the cache, the changed extrusion did not.
    const size_t second = out.find("b.scad (exported .csg)");
    ASSERT_NE(second, std::string::npos) << out;
    EXPECT_NE(out.find("1 distinct one(s) cached from an earlier load", second), std::string::npos) << out;
}


// What openscad had to evaluate is kept on disk: a second process reads it back and runs no
// openscad for it (the subtree cache's files, core/cache_file.h, written whole or not at all).
TEST(ScadCli, ASecondProcessReadsOpenscadsSubtreeFromTheDiskCache) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string model = dir.file("m.scad");
    // Two non-convex children: a Minkowski sum csgray leaves to openscad.
    write(model, "minkowski() { difference() { cube(3); cube(1); } difference() { cube(1); cube(0.5); } }\n");
    const std::string run = "CSGRAY_CACHE_DIR=" + dir.file("cache") + " " + test::csgray_binary() + " info " + model + " 2>&1";
    std::string first, second;
    ASSERT_EQ(test::run_command(run, &first), 0) << first;
    EXPECT_NE(first.find("1 by openscad (1 process(es) run"), std::string::npos) << first;
    ASSERT_EQ(test::run_command(run, &second), 0) << second;
    EXPECT_NE(second.find("0 process(es) run; 1 read from the disk cache"), std::string::npos) << second;
    // No temporary left beside the entries.
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir.file("cache")))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// The first pass lists only what the model is made of: nothing outside a `!` root is evaluated
// (here a Minkowski sum openscad would have to run), and a torus counts as 3D beside a 2D object.
TEST(ScadCli, TheFirstPassFollowsTheRootAndCountsTori) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string rooted = dir.file("rooted.scad"), torus = dir.file("torus.scad");
    write(rooted, "!cube(1);\nminkowski() { difference() { cube(3); cube(1); } difference() { cube(1); cube(0.5); } }\n");
    write(torus, "rotate_extrude($fn = 30) translate([5, 0]) circle(1);\nsquare(2);\n");
    const std::string env = "CSGRAY_CACHE_DIR=" + dir.file("cache") + " ";
    std::string out;
    ASSERT_EQ(test::run_command(env + test::csgray_binary() + " info " + rooted + " 2>&1", &out), 0) << out;
    EXPECT_EQ(out.find("not plain CSG"), std::string::npos) << out;
    ASSERT_EQ(test::run_command(env + test::csgray_binary() + " info " + torus + " 2>&1", &out), 0) << out;
    EXPECT_EQ(out.find("every object of the model makes 2D geometry"), std::string::npos) << out;
    EXPECT_NE(out.find("beside 3D objects; ignored"), std::string::npos) << out;
}
