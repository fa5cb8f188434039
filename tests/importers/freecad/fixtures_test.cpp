// The FreeCAD importer against FreeCAD itself: fixture documents written by the real freecadcmd
// (tests/importers/freecad/make_fixtures.py, committed with their reference.json) are imported and judged
// by the oracle: the volume against FreeCAD's Shape.Volume of what it shows, and points FreeCAD
// classified (clear of the surface) against the oracle's membership, which checks placements
// and containers where a volume cannot. Renders of every fixture must agree between the cpu
// tracer and the oracle per pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/flatten.h"
#include "importers/freecad/fcstd_reader.h"
#include "oracle/oracle.h"
#include "oracle/volume.h"
#include "render_agreement.h"
#include "test_helpers.h"

namespace csgray {
namespace {

nlohmann::json load_reference(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

std::string fixture(const std::string& name) { return test::source_path("tests/importers/freecad/fixtures/" + name + ".FCStd"); }

std::vector<std::string> fixture_names() {
    std::vector<std::string> names;
    nlohmann::json refs = load_reference(test::source_path("tests/importers/freecad/fixtures/reference.json"));
    for (const auto& [name, ref] : refs.items()) names.push_back(name);
    return names;
}

// The import of `path` matches FreeCAD's reference entry.
void expect_matches_freecad(const std::string& path, const nlohmann::json& ref) {
    Tree tree;
    Diagnostics warnings;
    Status st = freecad::read_fcstd_file(path, tree, &warnings);
    ASSERT_TRUE(st.ok) << st.to_string();
    FlatScene scene = flatten(tree);
    double expected = ref["volume"].get<double>();
    double volume = oracle_volume(scene);
    EXPECT_NEAR(volume, expected, 0.01 * expected) << path;
    size_t wrong = 0;
    std::string which;
    for (const auto& s : ref["samples"]) {
        Vec3 p{s[0].get<double>(), s[1].get<double>(), s[2].get<double>()};
        bool inside = s[3].get<bool>();
        if (oracle_inside(scene, p) != inside) {
            ++wrong;
            which += " (" + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z) +
                     (inside ? " in)" : " out)");
        }
    }
    EXPECT_EQ(wrong, 0u) << path << ": FreeCAD disagrees at" << which;
}

class FreecadFixture : public testing::TestWithParam<std::string> {};

TEST_P(FreecadFixture, VolumeAndMembershipMatchFreeCAD) {
    auto refs = load_reference(test::source_path("tests/importers/freecad/fixtures/reference.json"));
    expect_matches_freecad(fixture(GetParam()), refs[GetParam()]);
}

// The cpu tracer (on the optimized tree) against the oracle (as imported), through the CLI, so
// the .FCStd dispatch is covered too. Small frames: the oracle tests every triangle of the
// tessellated shapes for every ray. Mesh leaves from BRep share edges exactly, so every pixel
// must agree; only coincident faces may own either id.
TEST_P(FreecadFixture, CpuAndOracleRendersAgreePerPixel) {
    if (GetParam() == "breps_binary") GTEST_SKIP() << "the shapes of 'breps', only stored in binary form";
    test::RenderAgreement a;
    // links.FCStd spreads small instances over a wide assembly: more pixels to see them.
    const std::string size = GetParam() == "links" ? "128x96" : "64x48";
    ASSERT_NO_FATAL_FAILURE(test::compare_cpu_and_oracle(fixture(GetParam()), {size, false, true}, a));
    EXPECT_GT(a.hits, a.pixels / (GetParam() == "links" ? 200 : 50));
    EXPECT_EQ(a.depth_mismatch, 0u) << "of " << a.pixels << " pixels";
    EXPECT_EQ(a.id_mismatch, 0u) << "of " << a.pixels << " pixels";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FreecadFixture, testing::ValuesIn(fixture_names()));

std::set<std::string> leaf_objects(const Tree& tree) {
    std::set<std::string> names;
    for (const Primitive& p : tree.primitives) names.insert(p.where.object);
    return names;
}

// Re-runs the fixture script with the installed FreeCAD and checks that today's FreeCAD writes
// documents that still import to its own volumes and memberships, and that the committed
// reference still holds. Slow (about 25-60 s: freecadcmd starts, builds and recomputes every
// fixture, FEM, CAM and Draft included); skipped where freecadcmd is not installed.
TEST(FreecadFixtures, RegeneratedByFreeCADStillMatch) {
    if (test::run_command("command -v freecadcmd >/dev/null 2>&1") != 0) GTEST_SKIP() << "freecadcmd not installed";
    test::TempDir dir;
    std::string home = dir.file("home"), out = dir.file("out");
    ASSERT_EQ(test::run_command("mkdir -p " + home + " " + out), 0);
    std::string log;
    int rc = test::run_command("HOME=" + home + " CSGRAY_FIXTURE_DIR=" + out + " timeout 120 freecadcmd " +
                                   test::source_path("tests/importers/freecad/make_fixtures.py"),
                               &log);
    ASSERT_EQ(rc, 0) << log;
    auto fresh = load_reference(out + "/reference.json");
    auto committed = load_reference(test::source_path("tests/importers/freecad/fixtures/reference.json"));
    ASSERT_EQ(fresh.size(), committed.size()) << "rerun make_fixtures.py and commit its output";
    for (const auto& [name, ref] : fresh.items()) {
        ASSERT_TRUE(committed.contains(name)) << name << ": rerun make_fixtures.py and commit its output";
        double a = ref["volume"].get<double>(), b = committed[name]["volume"].get<double>();
        EXPECT_NEAR(a, b, 1e-6 * b) << name << ": FreeCAD's volume changed; rerun make_fixtures.py";
        expect_matches_freecad(out + "/" + name + ".FCStd", ref);
    }
}

TEST(FreecadImport, ShowsWhatFreeCADShows) {
    Tree tree;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture("visibility"), tree).ok);
    // Hidden: a hidden box, the inside of a hidden App::Part, the operands the GUI hid. Shown:
    // what its stored Visibility shows, the operands of a hidden Cut and an operand shown again
    // beside its Cut (leaves carry their input's name).
    EXPECT_EQ(leaf_objects(tree), (std::set<std::string>{"Shown", "HiddenCutBase", "HiddenCutTool", "VisibleCutBase",
                                                          "VisibleCutTool", "ShownOperand", "HiddenOperand"}));
    size_t shown_operand = 0;
    for (const Primitive& p : tree.primitives) shown_operand += p.where.object == "ShownOperand";
    EXPECT_EQ(shown_operand, 2u);  // by itself and as the Cut's base
}

TEST(FreecadImport, LeavesNameTheirObjectAndLabel) {
    Tree tree;
    std::string path = fixture("primitives");
    ASSERT_TRUE(freecad::read_fcstd_file(path, tree).ok);
    auto names = leaf_objects(tree);
    EXPECT_TRUE(names.count("Box (Brick)"));
    EXPECT_TRUE(names.count("Torus"));
    for (const Primitive& p : tree.primitives) EXPECT_EQ(p.where.file, path);
    // Every primitive of the Part workbench is exact, none a mesh.
    for (const Primitive& p : tree.primitives) EXPECT_NE(p.kind, PrimitiveKind::Mesh) << p.where.object;
    bool torus = false;
    for (const Primitive& p : tree.primitives) torus |= p.kind == PrimitiveKind::Torus;
    EXPECT_TRUE(torus);
}

TEST(FreecadImport, PartDesignBodiesAndOtherShapesBecomeMeshes) {
    Tree tree;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture("containers"), tree).ok);
    std::set<std::string> meshes;
    for (const Primitive& p : tree.primitives)
        if (p.kind == PrimitiveKind::Mesh) meshes.insert(p.where.object);
    EXPECT_EQ(meshes, (std::set<std::string>{"Body", "TopBody"}));
}

// Imports fixture `name` into `tree`: it must warn once, about `object`, with `text` in the message.
void import_warning_once(const std::string& name, const std::string& object, const std::string& text, Tree& tree) {
    Diagnostics warnings;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture(name), tree, &warnings).ok);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].where.object, object);
    EXPECT_NE(warnings[0].message.find(text), std::string::npos) << warnings[0].message;
}

TEST(FreecadImport, StaleStoredShapeWarnsAndParametersWin) {
    Tree tree;
    ASSERT_NO_FATAL_FAILURE(import_warning_once("stale", "StaleBox", "disagrees with the parameters", tree));
    EXPECT_NEAR(oracle_volume(flatten(tree)), 20.0, 0.2);  // Length 5, not the stored 2
}

TEST(FreecadImport, UnmappedParametersFallBackToTheStoredShapeWithAWarning) {
    Tree tree;
    import_warning_once("sectors", "TorusProfile", "partial tube profile", tree);
}

TEST(FreecadImport, CleanFixturesImportWithoutWarnings) {
    for (const char* name : {"primitives", "booleans", "containers", "breps", "breps_binary", "visibility", "links",
                             "xlinks", "features", "oldstyle", "nongeometric"}) {
        Tree tree;
        Diagnostics diagnostics;
        ASSERT_TRUE(freecad::read_fcstd_file(fixture(name), tree, &diagnostics).ok) << name;
        for (const Diagnostic& d : diagnostics)  // notes (objects skipped) are fine
            EXPECT_EQ(d.severity, Diagnostic::Severity::Note) << name << ": " << d.to_string();
    }
}

TEST(FreecadImport, LinksArraysAndOtherFilesBecomeCopiesOfTheirTargets) {
    Tree tree;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture("links"), tree).ok);
    std::map<std::string, int> count;
    for (const Primitive& p : tree.primitives) ++count[p.where.object];
    // Plain, Transformed, three shown elements of Array: the hidden box five times. The
    // cylinder: Scaled, FlatArray's three, GroupLink. The sub-assembly twice.
    EXPECT_EQ(count["LinkedBox"], 5);
    EXPECT_EQ(count["LinkedCylinder"], 5);
    EXPECT_EQ(count["GroupSphere"], 1);
    EXPECT_EQ(count["SubBox"], 2);
    EXPECT_EQ(count["SubSphere"], 3);  // and once through SubLink's sub-name
    Tree x;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture("xlinks"), x).ok);
    std::set<std::string> files;
    for (const Primitive& p : x.primitives) files.insert(p.where.file);
    EXPECT_EQ(files, (std::set<std::string>{fixture("xlinks"), test::source_path("tests/importers/freecad/fixtures/lib/parts.FCStd")}));
}

}  // namespace
}  // namespace csgray
