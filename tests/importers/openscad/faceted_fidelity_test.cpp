// --fidelity faceted: spheres and cylinders become the convex polyhedra OpenSCAD 2021.01 itself
// tessellates from $fn/$fa/$fs. Judged against the real openscad: the vertices of each primitive
// equal those of openscad's STL export, and whole models trace to the depths of openscad's own
// rendered mesh. Skipped when openscad is not installed (tools/bootstrap.sh installs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/flatten.h"
#include "core/frame_io.h"
#include "core/tree.h"
#include "ground_truth/mesh_boolean.h"
#include "importers/openscad/csg_nodes.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"
#include "openscad_oracle.h"
#include "oracle/oracle.h"
#include "test_helpers.h"

using namespace csgray;
using namespace csgray::openscad;
namespace scad = csgray::test::scad;

namespace {

#define REQUIRE_OPENSCAD() CSGRAY_REQUIRE_OPENSCAD()

void write(const std::string& path, const std::string& text) { test::write_file(path, text); }

Status read_faceted(const std::string& path, Tree& t) {
    ScadOptions options;
    options.fidelity = Fidelity::Faceted;
    return read_scad_file(path, t, nullptr, options);
}

// openscad's own mesh of the whole model (binary STL: float corners, rounded to about 6e-8 of the
// coordinates) as a tree of one mesh leaf.
Tree mesh_tree(TriangleMesh m) {
    Tree whole;
    whole.meshes.push_back(std::move(m));
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = 0;
    whole.root = whole.add_leaf(p);
    return whole;
}

TEST(FacetedFidelity, FragmentsFollowOpenscad) {
    EXPECT_EQ(openscad_fragments(1, 8, 2, 12), 8);
    EXPECT_EQ(openscad_fragments(1, 2.5, 2, 12), 3);
    EXPECT_EQ(openscad_fragments(1, 7.9, 2, 12), 7);
    EXPECT_EQ(openscad_fragments(1e-7, 30, 2, 12), 3);          // below GRID_FINE
    EXPECT_EQ(openscad_fragments(10, 0, 2, 12), 30);            // min(360/12, 31.4)
    EXPECT_EQ(openscad_fragments(1, 0, 2, 12), 5);              // at least 5
    EXPECT_EQ(openscad_fragments(0.01, 0, 0.001, 0.001), 7);    // both clamped to 0.01
    EXPECT_EQ(openscad_fragments(1, std::nan(""), 2, 12), 3);
}

TEST(FacetedFidelity, VerticesEqualOpenscadsStl) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::vector<std::string> models = {
        "sphere(r = 1, $fn = 8);",
        "sphere(r = 1, $fn = 7);",
        "sphere(r = 2, $fn = 3);",
        "sphere(r = 10);",
        "sphere(d = 3, $fa = 5, $fs = 0.1);",
        "sphere(r = 0.01, $fa = 0.001, $fs = 0.001);",
        "translate([1, 2, 3]) rotate([30, 10, 0]) scale([1, 2, 0.5]) sphere(r = 2, $fn = 10);",
        "cylinder(r = 2, h = 3, $fn = 6);",
        "cylinder(r = 5, h = 1);",
        "cylinder(r = 1, h = 4, center = true, $fa = 7, $fs = 0.3);",
        "cylinder(r1 = 2, r2 = 0, h = 3, $fn = 5);",
        "cylinder(r1 = 0, r2 = 1.5, h = 2, center = true, $fa = 10, $fs = 0.5);",
        "cylinder(r1 = 3, r2 = 1, h = 2, $fn = 2.5);",
        "rotate([0, 45, 0]) cylinder(d1 = 4, d2 = 6, h = 5, $fs = 1);",
    };
    for (size_t i = 0; i < models.size(); ++i) {
        SCOPED_TRACE(models[i]);
        const std::string scad = dir.file("m" + std::to_string(i) + ".scad");
        write(scad, models[i] + "\n");
        Tree t;
        Status st = read_faceted(scad, t);
        ASSERT_TRUE(st.ok) << st.to_string();
        ASSERT_EQ(t.primitives.size(), 1u);
        const Primitive& p = t.primitives[0];
        ASSERT_EQ(p.kind, PrimitiveKind::ConvexPolyhedron);
        std::vector<Vec3> ours;
        for (const Vec3& v : t.polyhedra[p.shape].vertices) ours.push_back(p.transform.point(v));

        const TriangleMesh m = scad::openscad_file_mesh(dir, scad, "m" + std::to_string(i));
        scad::expect_same_vertices(ours, m.vertices, 1e-6 * scad::coordinate_scale(m.vertices));
    }
}

TEST(FacetedFidelity, SmoothIsTheDefaultAndCubesStay) {
    Tree smooth, faceted;
    const char* text = "sphere($fn = 0, $fa = 12, $fs = 2, r = 1);\ncylinder($fn = 9, h = 1, r1 = 1, r2 = 0);\ncube(1);\n";
    ASSERT_TRUE(parse_csg(text, "t.csg", smooth).ok);
    CsgReadOptions options;
    options.fidelity = Fidelity::Faceted;
    ASSERT_TRUE(parse_csg(text, "t.csg", faceted, nullptr, options).ok);
    ASSERT_EQ(smooth.primitives.size(), 3u);
    ASSERT_EQ(faceted.primitives.size(), 3u);
    EXPECT_EQ(smooth.primitives[0].kind, PrimitiveKind::Sphere);
    EXPECT_EQ(smooth.primitives[1].kind, PrimitiveKind::Cone);
    EXPECT_EQ(faceted.primitives[0].kind, PrimitiveKind::ConvexPolyhedron);
    EXPECT_EQ(faceted.primitives[1].kind, PrimitiveKind::ConvexPolyhedron);
    EXPECT_EQ(faceted.polyhedra[faceted.primitives[0].shape].vertices.size(), 5u * 3u);  // 5 fragments, 3 rings
    EXPECT_EQ(faceted.polyhedra[faceted.primitives[1].shape].vertices.size(), 10u);      // 9 + the apex
    EXPECT_EQ(faceted.primitives[2].kind, PrimitiveKind::Box);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(faceted.primitives[i].input_index, smooth.primitives[i].input_index);
        EXPECT_EQ(faceted.primitives[i].where.line, smooth.primitives[i].where.line);
    }
}

// Faceted depth against openscad's own mesh of the whole model (binary STL: float corners,
// about 6e-8 of the coordinates off; depths seen up to 1.9e-7 of the model's size apart, so the
// tolerance is 2e-6 of it).
// Only pixels inside one facet count (scad::for_each_facet_interior_pixel).
// At least `min_compared` facet-interior pixels per direction (default: a 50th of the grid).
void expect_faceted_depths_match(const std::string& example, int width, bool curved, int min_compared = -1) {
    SCOPED_TRACE(example);
    test::TempDir dir;
    Tree faceted, smooth;
    Status st = read_faceted(example, faceted);
    ASSERT_TRUE(st.ok) << st.to_string();
    st = read_scad_file(example, smooth);
    ASSERT_TRUE(st.ok) << st.to_string();
    TriangleMesh theirs = scad::openscad_file_mesh(dir, example, "whole");
    ASSERT_FALSE(theirs.triangles.empty());
    const Tree whole = mesh_tree(std::move(theirs));
    FlatScene a = flatten(faceted), b = flatten(whole), c = flatten(smooth);
    const double size = a.bounds.diagonal();
    const double tol = 2e-6 * size;  // 10x the worst seen (1.9e-7), from float corners at grazing facets
    for (Vec3 dir : {Vec3{-1, -0.7, -0.5}, Vec3{0.3, 1, -0.8}}) {
        const std::vector<Ray> rays = scad::grid_rays(a.bounds, dir, width);
        std::vector<RayHit> ha(rays.size());
        for (size_t i = 0; i < rays.size(); ++i) ha[i] = oracle_trace(a, rays[i]);
        int mismatched = 0, smooth_mismatched = 0;
        double worst = 0;
        const int compared = scad::for_each_facet_interior_pixel(ha, width, [&](size_t k) {
            const RayHit& h = ha[k];
            const RayHit hb = oracle_trace(b, rays[k]), hc = oracle_trace(c, rays[k]);
            if (!hb.hit() || std::fabs(hb.t - h.t) > tol) ++mismatched;
            if (hb.hit()) worst = std::max(worst, std::fabs(hb.t - h.t) / size);
            if (!hc.hit() || std::fabs(hc.t - hb.t) > tol) ++smooth_mismatched;
        });
        std::printf("%s: %d facet-interior pixels of %d compared: faceted %d mismatched (worst |dt| %.1e of the size), "
                    "smooth %d\n",
                    example.c_str(), compared, width * width, mismatched, worst, smooth_mismatched);
        EXPECT_EQ(mismatched, 0) << "of " << compared;
        EXPECT_GT(compared, min_compared >= 0 ? min_compared : width * width / 50);
        // The comparison can tell: the exact spheres and cones are off openscad's facets.
        if (curved) {
            EXPECT_GT(smooth_mismatched, compared / 10);
        }
    }
}

const char* kExamples = "/usr/share/openscad/examples/";

TEST(FacetedFidelity, CsgExampleTracesToOpenscadsMesh) {
    REQUIRE_OPENSCAD();
    const std::string path = std::string(kExamples) + "Basics/CSG.scad";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing";
    expect_faceted_depths_match(path, 200, true);
}

TEST(FacetedFidelity, Example001And003TraceToOpenscadsMesh) {
    REQUIRE_OPENSCAD();
    for (const char* name : {"Old/example001.scad", "Old/example003.scad"}) {  // 003: cubes only
        const std::string path = std::string(kExamples) + name;
        if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing";
        expect_faceted_depths_match(path, 200, std::string(name).find("001") != std::string::npos);
    }
}

// Every 3D example OpenSCAD ships, faceted against openscad's own STL of the whole model, on a
// 96 x 96 grid per direction (the facet-interior pixels of 2 x 9,216 rays are compared): small,
// because the cost is not the tracing but openscad's CGAL export of the whole model, from 0.2 s
// to over 5 minutes (example006) on the shared 2-core machine. CI takes the nine examples whose
// export took at most about 5 s there (about 25 s together, under a load average of 14);
// CSGRAY_SLOW_TESTS=1 adds the others. Not here: the 2D-only examples and echo.scad (no
// geometry), which the example walk in scad_runner_test covers, and Functions/functions.scad,
// two-unit cubes and spheres strewn over 400 units: even a 480 x 480 grid finds 0-3 pixels
// inside one facet there. CSG.scad, example001 and example003 are checked at 200 x 200 above.
const char* const kQuickFacetedExamples[] = {
    "Advanced/assert.scad",     "Advanced/offset.scad",     "Basics/LetterBlock.scad", "Basics/linear_extrude.scad",
    "Basics/projection.scad",   "Basics/text_on_cube.scad", "Old/example002.scad",
    "Old/example011.scad",      "Old/example014.scad",
};
const char* const kSlowFacetedExamples[] = {
    "Advanced/GEB.scad",          "Advanced/animation.scad",   "Advanced/children.scad",
    "Advanced/children_indexed.scad", "Advanced/surface_image.scad", "Basics/CSG-modules.scad",
    "Basics/logo.scad",           "Basics/logo_and_text.scad", "Basics/rotate_extrude.scad",
    "Old/example004.scad",        "Old/example005.scad",       "Old/example006.scad",
    "Old/example007.scad",        "Old/example008.scad",       "Old/example009.scad",
    "Old/example010.scad",        "Old/example012.scad",       "Old/example013.scad",
    "Old/example016.scad",        "Old/example017.scad",       "Old/example018.scad",
    "Old/example019.scad",        "Old/example020.scad",       "Old/example021.scad",
    "Old/example022.scad",        "Old/example023.scad",       "Old/example024.scad",
    "Parametric/candleStand.scad", "Parametric/sign.scad",
};

struct FacetedExample {
    std::string name;
    bool slow;
};

std::vector<FacetedExample> faceted_examples() {
    std::vector<FacetedExample> out;
    for (const char* n : kQuickFacetedExamples) out.push_back({n, false});
    for (const char* n : kSlowFacetedExamples) out.push_back({n, true});
    return out;
}

class FacetedExampleTest : public testing::TestWithParam<FacetedExample> {};

TEST_P(FacetedExampleTest, TracesToOpenscadsMesh) {
    REQUIRE_OPENSCAD();
    const FacetedExample& e = GetParam();
    if (e.slow && !std::getenv("CSGRAY_SLOW_TESTS"))
        GTEST_SKIP() << "openscad's export of " << e.name << " takes minutes; set CSGRAY_SLOW_TESTS=1";
    const std::string path = std::string(kExamples) + e.name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is missing";
    // Small models and fine facets leave few pixels inside one facet; a few dozen still tell.
    expect_faceted_depths_match(path, 96, false, 16);
}

INSTANTIATE_TEST_SUITE_P(ShippedExamples, FacetedExampleTest, testing::ValuesIn(faceted_examples()),
                         [](const testing::TestParamInfo<FacetedExample>& info) { return test::parameter_name(info.param.name); });

// The CLI: render/info/bench take --fidelity; the faceted render of a bundled export agrees
// with the oracle on every pixel and differs from the smooth one.
TEST(FacetedFidelity, CliRendersFacetedDepth) {
    test::TempDir dir;
    const std::string model = test::source_path("examples/openscad/CSG.csg");
    auto render = [&](const std::string& flags, const std::string& depth) {
        std::string out;
        int rc = test::run_command(test::csgray_binary() + " render " + model + " --size 96x72 " + flags +
                                       " --depth " + dir.file(depth),
                                   &out);
        EXPECT_EQ(rc, 0) << flags << ": " << out;
        PfmImage img;
        EXPECT_TRUE(read_pfm(dir.file(depth), img).ok);
        return img;
    };
    PfmImage cpu = render("--fidelity faceted", "f.pfm");
    PfmImage oracle = render("--fidelity faceted --renderer oracle --no-optimize", "o.pfm");
    PfmImage smooth = render("--fidelity smooth", "s.pfm");
    ASSERT_EQ(cpu.data.size(), oracle.data.size());
    ASSERT_EQ(cpu.data.size(), smooth.data.size());
    size_t hits = 0, mismatched = 0, differs_from_smooth = 0;
    for (size_t i = 0; i < cpu.data.size(); ++i) {
        const float a = cpu.data[i], b = oracle.data[i], c = smooth.data[i];
        if (std::isfinite(a) != std::isfinite(b)) {
            ++mismatched;
            continue;
        }
        if (!std::isfinite(a)) continue;
        ++hits;
        if (std::fabs(a - b) > 1e-5f * std::fabs(b)) ++mismatched;
        if (!std::isfinite(c) || std::fabs(a - c) > 1e-4f * std::fabs(a)) ++differs_from_smooth;
    }
    EXPECT_EQ(mismatched, 0u);
    EXPECT_GT(hits, cpu.data.size() / 10);
    EXPECT_GT(differs_from_smooth, hits / 20);

    std::string out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " info " + model + " --fidelity faceted", &out), 0) << out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " bench " + model +
                                    " --fidelity faceted --frames 1 --warmup 0 --size 16x12",
                                &out),
              0)
        << out;
    EXPECT_NE(test::run_command(test::csgray_binary() + " render " + model + " --fidelity round -o " +
                                    dir.file("x.png"),
                                &out),
              0);
}

}  // namespace

// ---------------------------------------------------------------- in-process node kinds

// Each node kind csgray evaluates itself (subtree_eval.h), in a small model, against openscad's
// own STL of the same model, faceted trace per pixel; and none of them may have needed openscad
// beyond the .csg export.
struct NodeCase {
    const char* name;
    const char* scad;
};

const NodeCase kNodeCases[] = {
    {"linear_extrude_twist_scale",
     "linear_extrude(height = 6, twist = 75, slices = 9, scale = [0.4, 0.9]) difference() {\n"
     "  square([6, 4], center = true); translate([1, 0]) circle(1.2, $fn = 14); }"},
    {"linear_extrude_center_default_slices", "linear_extrude(height = 3, center = true, twist = -40) square([5, 2]);"},
    {"rotate_extrude_partial", "rotate_extrude(angle = 215, $fn = 40) translate([4, 0]) polygon([[0, 0], [2, 0], [1, 3]]);"},
    {"rotate_extrude_full_hole",
     "rotate_extrude($fn = 30) difference() { translate([3, -1]) square([2, 4]); translate([4, 1]) circle(0.5, $fn = 10); }"},
    {"hull_3d", "hull() { sphere(2, $fn = 16); translate([6, 1, 2]) cylinder(r1 = 1, r2 = 0.3, h = 3, $fn = 12); "
                "translate([0, 5, -1]) cube([1, 2, 3]); }"},
    {"hull_2d_extruded", "linear_extrude(2) hull() { circle(1, $fn = 9); translate([5, 2]) square(1); }"},
    {"minkowski_3d", "minkowski() { cube([6, 4, 1]); cylinder(r = 1.5, h = 1, $fn = 10); }"},
    {"minkowski_union_child", "minkowski() { union() { cube([3, 1, 1]); translate([0, 2, 0]) cube([1, 3, 1]); } "
                              "sphere(0.6, $fn = 8); }"},
    {"minkowski_nonconvex_child", "minkowski() { linear_extrude(2) difference() { square(6); translate([2, 2]) square(2); } "
                                  "sphere(0.7, $fn = 8); }"},
    {"minkowski_nonconvex_three_children", "minkowski() { cube([1, 1, 0.5]); rotate_extrude($fn = 12) translate([3, 0]) "
                                           "square(1); cylinder(r = 0.4, h = 0.3, $fn = 6); }"},
    {"minkowski_2d_extruded", "linear_extrude(1.5) minkowski() { square([4, 2]); circle(0.8, $fn = 12); }"},
    {"resize_auto", "resize([10, 0, 0], auto = true) sphere(2, $fn = 20);"},
    {"resize_2d", "linear_extrude(1) resize([8, 3]) circle(1, $fn = 24);"},
    {"offset_round", "linear_extrude(2) offset(r = 1, $fn = 16) difference() { square(5); translate([1, 1]) square(2); }"},
    {"offset_chamfer", "linear_extrude(2) offset(delta = -0.5, chamfer = true) polygon([[0, 0], [6, 0], [3, 5]]);"},
    {"booleans_2d", "linear_extrude(1) intersection() { circle(3, $fn = 20); square([4, 8], center = true); }\n"
                    "translate([8, 0, 0]) linear_extrude(1) union() { square(2); translate([1, 1]) square(2); }"},
    {"polygon_paths", "linear_extrude(2) polygon(points = [[0, 0], [8, 0], [8, 8], [0, 8], [2, 2], [6, 2], [4, 6]], "
                      "paths = [[0, 1, 2, 3], [4, 5, 6]]);"},
    {"text", "linear_extrude(1) text(\"Ab&9\", size = 6, halign = \"center\", $fn = 12);"},
    {"mirrored_2d", "linear_extrude(1) mirror([1, 0]) polygon([[0, 0], [4, 0], [1, 3]]);"},
    {"scaled_to_3d_primitives_in_hull", "hull() { scale([2, 1, 1]) sphere(1, $fn = 10); translate([0, 0, 4]) cube(1, center = true); }"},
};

namespace {

// A case's model, written to dir/<name>.scad; its path.
std::string write_case(const test::TempDir& dir, const NodeCase& c) {
    const std::string path = dir.file(std::string(c.name) + ".scad");
    std::ofstream(path) << c.scad << "\n";
    return path;
}

// The model read faceted, as the pipeline reads it (with CGAL's corefinement for 3D booleans
// when `with_mesh_boolean`), counting in `stats` how each subtree was evaluated.
::testing::AssertionResult read_in_process(const std::string& path, bool with_mesh_boolean, Tree& t,
                                           SubtreeEvaluationStats& stats) {
    ScadOptions options;
    options.fidelity = Fidelity::Faceted;
    options.subtree_stats = &stats;
    if (with_mesh_boolean) options.mesh_boolean = ground_truth::mesh_boolean;
    const Status st = read_scad_file(path, t, nullptr, options);
    if (!st.ok) return ::testing::AssertionFailure() << st.to_string();
    return ::testing::AssertionSuccess();
}

}  // namespace

class InProcessNodeTest : public testing::TestWithParam<NodeCase> {};

TEST_P(InProcessNodeTest, TracesToOpenscadsMeshWithoutOpenscadSubprocesses) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string path = write_case(dir, GetParam());
    SubtreeEvaluationStats stats;
    Tree t;
    ASSERT_TRUE(read_in_process(path, false, t, stats));
    EXPECT_GT(stats.in_process + stats.reused, 0u);
    EXPECT_EQ(stats.by_openscad, 0u) << stats.first_fallback;
    expect_faceted_depths_match(path, 96, false, 16);
}

INSTANTIATE_TEST_SUITE_P(NodeKinds, InProcessNodeTest, testing::ValuesIn(kNodeCases),
                         [](const testing::TestParamInfo<NodeCase>& info) { return std::string(info.param.name); });

// import() of an STL and of an OFF, and surface() of a .dat, resolved from the .scad's folder.
TEST(InProcessNodes, ImportAndSurfaceTraceToOpenscadsMesh) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    std::ofstream(dir.file("part.scad")) << "difference() { cube(4); translate([1, 1, -1]) cylinder(r = 1, h = 6, $fn = 9); }\n";
    ASSERT_TRUE(scad::openscad_export(dir.file("part.scad"), dir.file("part.stl")));  // ASCII, as -o writes it
    ASSERT_TRUE(scad::openscad_export(dir.file("part.scad"), dir.file("part.off")));
    std::ofstream(dir.file("h.dat")) << "# heights\n1 2 3 2\n0 1 4 1\n2 2 2 0\n";
    const std::string path = dir.file("files.scad");
    std::ofstream(path) << "import(\"part.stl\");\ntranslate([6, 0, 0]) import(\"part.off\");\n"
                           "translate([0, 8, 0]) surface(file = \"h.dat\", center = true);\n";
    SubtreeEvaluationStats stats;
    Tree t;
    ASSERT_TRUE(read_in_process(path, false, t, stats));
    EXPECT_EQ(stats.by_openscad, 0u) << stats.first_fallback;
    expect_faceted_depths_match(path, 96, false, 16);
}

// projection(), with and without cut, of parts and of a 3D difference (CGAL's corefinement, as
// the pipeline hands it in), and a 3D intersection below a hull.
const NodeCase kBooleanCases[] = {
    {"projection_union", "linear_extrude(1) projection() { sphere(3, $fn = 12); translate([4, 0, -5]) cube([2, 6, 2]); }"},
    {"projection_cut_difference",
     "linear_extrude(1) projection(cut = true) translate([0, 0, -0.5]) difference() { cube(6, center = true); "
     "cylinder(r = 2, h = 8, center = true, $fn = 10); }"},
    // example021's idiom: sections of a rotated difference cross, so the section is made by 2D
    // booleans of the operands' sections (no CGAL), crossings on Clipper's grid.
    {"projection_cut_rotated_difference",
     "linear_extrude(1) projection(cut = true) translate([0, 0, 1]) rotate([30, 20, 0]) difference() { "
     "sphere(5, $fn = 16); cylinder(r = 2, h = 12, center = true, $fn = 12); "
     "rotate([90, 0, 0]) cylinder(r = 1.5, h = 12, center = true, $fn = 12); }"},
    // GEB.scad's idiom: a straight-stroked letter's caps have zero-area triangles (collinear
    // outline points), which CGAL counts as self-intersections until they are flipped away.
    {"projection_of_intersected_letters",
     "linear_extrude(1) projection() intersection() { "
     "linear_extrude(height = 20, center = true) text(\"E\", size = 10, halign = \"center\", valign = \"center\", "
     "font = \"Liberation Sans\"); rotate([90, 0, 0]) linear_extrude(height = 20, center = true) "
     "text(\"L\", size = 10, halign = \"center\", valign = \"center\", font = \"Liberation Sans\"); }"},
    {"hull_of_intersection", "hull() intersection() { sphere(3, $fn = 14); translate([2, 0, 0]) cube(4, center = true); }"},
};

class InProcessBooleanTest : public testing::TestWithParam<NodeCase> {};

TEST_P(InProcessBooleanTest, TracesToOpenscadsMeshWithoutOpenscadSubprocesses) {
    REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string path = write_case(dir, GetParam());
    SubtreeEvaluationStats stats;
    Tree t;
    ASSERT_TRUE(read_in_process(path, true, t, stats));
    EXPECT_EQ(stats.by_openscad, 0u) << stats.first_fallback;
    // The comparison reads the model again, with the same evaluation as the pipeline's.
    test::TempDir d2;
    TriangleMesh theirs = scad::openscad_file_mesh(d2, path, "whole");
    ASSERT_FALSE(theirs.triangles.empty());
    const Tree whole = mesh_tree(std::move(theirs));
    FlatScene a = flatten(t), b = flatten(whole);
    const double tol = 2e-6 * a.bounds.diagonal();
    int compared = 0, mismatched = 0;
    for (Vec3 direction : {Vec3{-1, -0.7, -0.5}, Vec3{0.3, 1, -0.8}}) {
        const std::vector<Ray> rays = scad::grid_rays(b.bounds, direction, 96);
        for (const Ray& r : rays) {
            RayHit ha = oracle_trace(a, r), hb = oracle_trace(b, r);
            if (ha.hit() != hb.hit()) {
                ++mismatched;
                continue;
            }
            if (!ha.hit()) continue;
            ++compared;
            if (std::fabs(ha.t - hb.t) > tol) ++mismatched;
        }
    }
    EXPECT_GT(compared, 500);
    // Silhouette pixels may go either way by a float ulp of openscad's STL corners.
    EXPECT_LE(mismatched, compared / 200) << "of " << compared;
}

INSTANTIATE_TEST_SUITE_P(Booleans, InProcessBooleanTest, testing::ValuesIn(kBooleanCases),
                         [](const testing::TestParamInfo<NodeCase>& info) { return std::string(info.param.name); });
