// `csgray convert` and `csgray scene` as a user runs them: the real binary, real files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "exporters/openscad/csg_writer.h"
#include "importers/native/scene_json.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

std::string csgray(const std::string& args) { return test::csgray_binary() + " " + args; }

using test::read_file;
using test::write_file;

size_t files_in(const std::string& dir) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) ++n, (void)e;
    return n;
}

const char* kModel = "difference() {\n  cube(size = [2, 2, 2], center = true);\n  color([1, 0, 0, 1]) sphere(r = 1.3);\n}\n";

TEST(ConvertCli, CsgToNativeAndBackGivesTheSameText) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("m.csgb")), &out), 0) << out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csgb") + " " + dir.file("m.json")), &out), 0) << out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.json") + " " + dir.file("a.csg")), &out), 0) << out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("b.csg")), &out), 0) << out;
    // The header comment names the source; the model text after it is identical.
    auto body = [](std::string s) { return s.substr(s.find('\n') + 1); };
    EXPECT_EQ(body(read_file(dir.file("a.csg"))), body(read_file(dir.file("b.csg"))));
    ASSERT_EQ(test::run_command(csgray("render " + dir.file("m.json") + " --size 32x24 -o " + dir.file("m.png")), &out), 0) << out;
    // An existing output is replaced only with --force (docs/robustness.md, "Outputs").
    ASSERT_EQ(test::run_command(csgray("render " + dir.file("m.csgb") + " --size 32x24 --force -o " + dir.file("m.png")), &out), 0) << out;
}

TEST(ConvertCli, RefusesToOverwriteAnExistingOutput) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    write_file(dir.file("out.csgb"), "keep me");
    std::string out;
    EXPECT_NE(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("out.csgb")), &out), 0);
    EXPECT_NE(out.find("--force"), std::string::npos) << out;
    EXPECT_NE(out.find("out.csgb"), std::string::npos) << out;
    EXPECT_EQ(read_file(dir.file("out.csgb")), "keep me");
}

TEST(ConvertCli, ForceReplacesTheOutput) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    write_file(dir.file("out.json"), "old");
    std::string out;
    ASSERT_EQ(test::run_command(csgray("convert --force " + dir.file("m.csg") + " " + dir.file("out.json")), &out), 0) << out;
    EXPECT_NE(read_file(dir.file("out.json")).find("csgray-scene"), std::string::npos);
}

TEST(ConvertCli, NeverOverwritesTheInput) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    EXPECT_NE(test::run_command(csgray("convert --force " + dir.file("m.csg") + " " + dir.file("m.csg")), &out), 0);
    EXPECT_NE(out.find("input"), std::string::npos) << out;
    // The same file under another name.
    EXPECT_NE(test::run_command("cd " + dir.path() + " && " + csgray("convert --force m.csg ./m.csg"), &out), 0);
    fs::create_symlink(dir.file("m.csg"), dir.file("link.csg"));
    EXPECT_NE(test::run_command(csgray("convert --force " + dir.file("m.csg") + " " + dir.file("link.csg")), &out), 0);
    // A hard link is the same inode under a name of its own, and --to cannot sneak past either.
    fs::create_hard_link(dir.file("m.csg"), dir.file("hard.csg"));
    EXPECT_NE(test::run_command(csgray("convert --force " + dir.file("m.csg") + " " + dir.file("hard.csg")), &out), 0);
    EXPECT_NE(out.find("input"), std::string::npos) << out;
    EXPECT_NE(test::run_command(csgray("convert --force --to fcstd " + dir.file("m.csg") + " " + dir.file("hard.csg")), &out), 0);
    EXPECT_EQ(read_file(dir.file("m.csg")), kModel);
}

TEST(ConvertCli, LeavesNoPartialOutputOnFailure) {
    test::TempDir dir;
    write_file(dir.file("bad.csg"), "difference() {\n  cube(1);\n  sphere(r = );\n}\n");
    write_file(dir.file("bad.json"), "{\"format\": \"csgray-scene\", \"version\": 1, \"root\": 5, \"nodes\": [], \"primitives\": []}");
    write_file(dir.file("bad.csgb"), std::string("\x89" "CSGB\r\n\x1a", 8) + std::string(20, '\0'));
    for (const char* in : {"bad.csg", "bad.json", "bad.csgb"}) {
        std::string out;
        EXPECT_NE(test::run_command(csgray("convert " + dir.file(in) + " " + dir.file("out.csgb")), &out), 0) << in;
        EXPECT_NE(out.find(in), std::string::npos) << "the error names the input: " << out;
        EXPECT_FALSE(fs::exists(dir.file("out.csgb"))) << in;
    }
    EXPECT_EQ(files_in(dir.path()), 3u) << "no temporary files left behind";
    std::string out;
    EXPECT_NE(test::run_command(csgray("convert " + dir.file("bad.json") + " " + dir.file("out.xyz")), &out), 0);
    EXPECT_NE(out.find("unsupported output format"), std::string::npos) << out;
}

// Random trees (fixed seeds, every kind; a torus crosses .csg as rotate_extrude of a circle)
// through both native formats and back: the .csg text is the same, byte for byte after the header,
// as the .csg read and written directly.
TEST(ConvertCli, RandomTreesThroughNativeFormatsComeBackExact) {
    test::TempDir dir;
    int tested = 0, with_torus = 0;
    for (uint64_t seed = 1; tested < 4 && seed < 40; ++seed) {
        Tree tree = test::random_tree(seed, {3, 12, 0.3, 1.0});
        ++tested;
        for (const Primitive& p : tree.primitives)
            if (p.kind == PrimitiveKind::Torus) {
                ++with_torus;
                break;
            }
        std::string text;
        ASSERT_TRUE(exporters::write_csg_text(tree, text).ok);
        write_file(dir.file("a.csg"), text);
        std::string out;
        for (const char* step : {"a.csg b.csgb", "b.csgb c.json", "c.json d.csg", "a.csg e.csg"})
            ASSERT_EQ(test::run_command("cd " + dir.path() + " && " + csgray(std::string("convert --force ") + step), &out), 0) << step << ": " << out;
        auto body = [](std::string s) { return s.substr(s.find('\n') + 1); };
        EXPECT_EQ(body(read_file(dir.file("d.csg"))), body(read_file(dir.file("e.csg")))) << "seed " << seed;
    }
    EXPECT_EQ(tested, 4);
    EXPECT_GT(with_torus, 0) << "the seeds should exercise the torus";
}

TEST(ConvertCli, ToForcesTheFormatAndRejectsUnknownOnes) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    ASSERT_EQ(test::run_command(csgray("convert --to json " + dir.file("m.csg") + " " + dir.file("m.txt")), &out), 0) << out;
    EXPECT_NE(read_file(dir.file("m.txt")).find("csgray-scene"), std::string::npos);
    ASSERT_EQ(test::run_command(csgray("convert --to FCStd " + dir.file("m.csg") + " " + dir.file("m.zip")), &out), 0) << out;
    EXPECT_EQ(read_file(dir.file("m.zip")).substr(0, 2), "PK");
    EXPECT_NE(test::run_command(csgray("convert --to nope " + dir.file("m.csg") + " " + dir.file("m.nope")), &out), 0);
    EXPECT_NE(out.find("--to"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir.file("m.nope")));
}

TEST(ConvertCli, FcstdOutputIsProtectedLikeEveryOther) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    write_file(dir.file("old.FCStd"), "keep me");
    std::string out;
    EXPECT_NE(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("old.FCStd")), &out), 0);
    EXPECT_NE(out.find("--force"), std::string::npos) << out;
    EXPECT_EQ(read_file(dir.file("old.FCStd")), "keep me");
    ASSERT_EQ(test::run_command(csgray("convert --force " + dir.file("m.csg") + " " + dir.file("old.FCStd")), &out), 0) << out;
    EXPECT_EQ(read_file(dir.file("old.FCStd")).substr(0, 2), "PK");
    // A folder that does not exist: an error naming the output, and nothing written anywhere.
    EXPECT_NE(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("no/such/m.FCStd")), &out), 0);
    EXPECT_NE(out.find("no/such/m.FCStd"), std::string::npos) << out;
    EXPECT_EQ(files_in(dir.path()), 2u);
}

TEST(ConvertCli, LossyStepsWarnAndNameWhatWasApproximated) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("m.stl")), &out), 0) << out;
    EXPECT_NE(out.find("warning"), std::string::npos) << out;
    EXPECT_NE(out.find("approximated"), std::string::npos) << out;
    EXPECT_GT(fs::file_size(dir.file("m.stl")), 84u);
    // A torus (native JSON can hold one) is faceted by OpenSCAD: the .scad output says so.
    Tree tree;
    Primitive torus;
    torus.kind = PrimitiveKind::Torus;
    torus.torus_minor = 0.3;
    tree.root = tree.add_leaf(torus);
    ASSERT_TRUE(native::write_json_file(dir.file("t.json"), tree).ok);
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("t.json") + " " + dir.file("t.scad")), &out), 0) << out;
    EXPECT_NE(out.find("torus"), std::string::npos) << out;
    EXPECT_NE(read_file(dir.file("t.scad")).find("rotate_extrude"), std::string::npos);
    // Exact conversions stay quiet.
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("m.json")), &out), 0) << out;
    EXPECT_EQ(out.find("warning"), std::string::npos) << out;
}

TEST(ConvertCli, GeneratedCheeseRendersFromCsg) {
    test::TempDir dir;
    std::string out;
    ASSERT_EQ(test::run_command(csgray("scene cheese --variant a -o " + dir.file("x.csg")), &out), 0) << out;
    EXPECT_NE(out.find("1002 primitives"), std::string::npos) << out;
    ASSERT_EQ(test::run_command(csgray("render " + dir.file("x.csg") + " --size 64x48 -o " + dir.file("x.png")), &out), 0) << out;
    EXPECT_TRUE(fs::exists(dir.file("x.png")));
}

TEST(ConvertCli, VerifyPublishesWhatTheRealProgramAccepts) {
    const bool freecad = test::run_command("command -v freecadcmd") == 0, openscad = test::run_command("command -v openscad") == 0;
    if (!freecad || !openscad) GTEST_SKIP() << "needs freecadcmd (freecad-python3) and openscad";
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    // The cube of side 2 minus the ball of radius 1.3 (which pokes out of every face).
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("m.FCStd") + " --verify"), &out), 0) << out;
    EXPECT_NE(out.find("verified: FreeCAD recomputed"), std::string::npos) << out;
    EXPECT_NE(out.find("every shape valid"), std::string::npos) << out;
    ASSERT_EQ(test::run_command(csgray("convert " + dir.file("m.FCStd") + " " + dir.file("back.scad") + " --verify"), &out), 0) << out;
    EXPECT_NE(out.find("verified: OpenSCAD read it back: 2 primitives"), std::string::npos) << out;
    EXPECT_EQ(files_in(dir.path()), 3u) << "the checked copies must be gone";
    // A program that refuses it: no output.
    EXPECT_NE(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("x.csg") + " --verify --openscad /bin/false"), &out), 0);
    EXPECT_FALSE(fs::exists(dir.file("x.csg")));
    // Formats no program here checks are refused before anything is written.
    EXPECT_NE(test::run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("x.csgb") + " --verify"), &out), 0);
    EXPECT_NE(out.find("has no program here to check it"), std::string::npos) << out;
    EXPECT_EQ(files_in(dir.path()), 3u);
}

TEST(SceneCli, WritesEveryFormatAndTheyLoadAlike) {
    test::TempDir dir;
    std::string out;
    for (const char* ext : {"csg", "scad", "pov", "csgb", "json"}) {
        const std::string path = dir.file(std::string("c.") + ext);
        ASSERT_EQ(test::run_command(csgray("scene city --variant a --seed 3 -o " + path), &out), 0) << out;
        EXPECT_GT(fs::file_size(path), 1000u) << ext;
    }
    for (const char* ext : {"csg", "csgb", "json"}) {
        ASSERT_EQ(test::run_command(csgray(std::string("render ") + dir.file(std::string("c.") + ext) + " --no-optimize --stats --size 16x12"), &out), 0)
            << out;
        EXPECT_NE(out.find("primitives      3385"), std::string::npos) << ext << ":\n" << out;
    }
    EXPECT_NE(read_file(dir.file("c.pov")).find("camera {"), std::string::npos);
}

TEST(SceneCli, RejectsUnknownScenesAndVariants) {
    test::TempDir dir;
    std::string out;
    EXPECT_NE(test::run_command(csgray("scene town -o " + dir.file("x.csg")), &out), 0);
    EXPECT_NE(test::run_command(csgray("scene city --variant d -o " + dir.file("x.csg")), &out), 0);
    EXPECT_NE(test::run_command(csgray("scene city -o " + dir.file("x.xyz")), &out), 0);
    EXPECT_NE(out.find("unsupported output format"), std::string::npos) << out;
    EXPECT_EQ(files_in(dir.path()), 0u);
}

}  // namespace
}  // namespace csgray
