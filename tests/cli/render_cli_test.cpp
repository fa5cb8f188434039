// `csgray render` as a user runs it: the real binary, real files, exit codes and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/frame_io.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

std::string render_cmd(const std::string& args) { return test::csgray_binary() + " render " + args; }

void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

TEST(RenderCli, HelpExplainsEveryFlag) {
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " --help", &out), 0) << out;
    EXPECT_NE(out.find("render"), std::string::npos) << out;
    ASSERT_EQ(test::run_command(render_cmd("--help"), &out), 0) << out;
    for (const char* flag : {"--output", "--renderer", "--size", "--eye", "--target", "--up", "--fov", "--depth",
                             "--normals", "--ids", "--stats", "--threads", "--max-iterations", "--no-optimize"})
        EXPECT_NE(out.find(flag), std::string::npos) << flag << " missing from:\n" << out;
}

TEST(RenderCli, WritesPngAndAovsOfTheRequestedSize) {
    test::TempDir dir;
    std::string out;
    int rc = test::run_command(render_cmd(test::source_path("examples/openscad/CSG.csg") + " -o " + dir.file("a.png") +
                                          " --size 64x40 --depth " + dir.file("d.pfm") + " --normals " +
                                          dir.file("n.pfm") + " --ids " + dir.file("i.pfm") + " --stats"),
                               &out);
    ASSERT_EQ(rc, 0) << out;
    for (const char* key : {"Mrays/s", "ms per frame", "tree height", "max stack depth", "max iterations"})
        EXPECT_NE(out.find(key), std::string::npos) << key << " missing from --stats:\n" << out;
    std::ifstream png(dir.file("a.png"), std::ios::binary);
    char sig[8] = {};
    png.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG");
    PfmImage depth, normals, ids;
    ASSERT_TRUE(read_pfm(dir.file("d.pfm"), depth).ok);
    ASSERT_TRUE(read_pfm(dir.file("n.pfm"), normals).ok);
    ASSERT_TRUE(read_pfm(dir.file("i.pfm"), ids).ok);
    EXPECT_EQ(depth.width, 64);
    EXPECT_EQ(depth.height, 40);
    EXPECT_EQ(depth.channels, 1);
    EXPECT_EQ(normals.channels, 3);
    // The fitted default view shows the model in the middle and background in the corners.
    EXPECT_TRUE(std::isinf(depth.data[0]));
    EXPECT_EQ(ids.data[0], -1.0f);
    size_t hits = 0;
    for (size_t i = 0; i < depth.data.size(); ++i) {
        if (std::isinf(depth.data[i])) continue;
        ++hits;
        EXPECT_GE(ids.data[i], 0.0f);
        float nx = normals.data[3 * i], ny = normals.data[3 * i + 1], nz = normals.data[3 * i + 2];
        EXPECT_NEAR(nx * nx + ny * ny + nz * nz, 1.0f, 1e-4f);
    }
    EXPECT_GT(hits, depth.data.size() / 10);
}

TEST(RenderCli, ExplicitCameraFollowsTheConvention) {
    // A unit cube seen from -y at distance 10 along the axis: the center pixel's depth is exact.
    test::TempDir dir;
    write_text(dir.file("cube.csg"), "cube(size = [2, 2, 2], center = true);\n");
    std::string out;
    ASSERT_EQ(test::run_command(render_cmd(dir.file("cube.csg") + " --size 3x3 --eye 0,-10,0 --target 0,0,0 --fov 30 --depth " +
                                           dir.file("d.pfm")),
                                &out),
              0)
        << out;
    PfmImage depth;
    ASSERT_TRUE(read_pfm(dir.file("d.pfm"), depth).ok);
    EXPECT_NEAR(depth.data[4], 9.0f, 1e-5f);  // center pixel of 3x3: the ray along the axis
}

TEST(RenderCli, MalformedFileFailsWithLocationAndLeavesNoOutput) {
    test::TempDir dir;
    write_text(dir.file("bad.csg"), "union() {\n  cube(size = [1, 1, 1]);\n  sphere(r = );\n}\n");
    std::string out;
    int rc = test::run_command(render_cmd(dir.file("bad.csg") + " -o " + dir.file("out.png") + " --depth " + dir.file("d.pfm")), &out);
    EXPECT_NE(rc, 0);
    EXPECT_NE(out.find(dir.file("bad.csg") + ":3:"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir.file("out.png")));
    EXPECT_FALSE(fs::exists(dir.file("d.pfm")));
    // No temporary file left in the output folder either.
    size_t entries = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) entries += (e.path().filename() != "bad.csg");
    EXPECT_EQ(entries, 0u);
}

TEST(RenderCli, BadFlagsAreRefusedClearly) {
    std::string out;
    std::string model = test::source_path("examples/openscad/CSG.csg");
    EXPECT_NE(test::run_command(render_cmd(model + " -o /tmp/x.png --size 10by10"), &out), 0);
    EXPECT_NE(out.find("--size"), std::string::npos) << out;
    EXPECT_NE(test::run_command(render_cmd(model + " -o /tmp/x.png --eye 1,2"), &out), 0);
    EXPECT_NE(out.find("--eye"), std::string::npos) << out;
    EXPECT_NE(test::run_command(render_cmd(model + " -o /tmp/x.png --renderer nope"), &out), 0);
    EXPECT_NE(test::run_command(render_cmd("/nonexistent.csg -o /tmp/x.png"), &out), 0);
}

std::string nested(int depth, const std::string& open, const std::string& leaf, const std::string& sibling) {
    std::string text;
    text.reserve(size_t(depth) * (open.size() + sibling.size() + 8));
    for (int i = 0; i < depth; ++i) text += open + " {\n";
    text += leaf + "\n";
    for (int i = 0; i < depth; ++i) text += sibling + "}\n";
    return text;
}

TEST(RenderCli, HundredThousandNestedUnionsRender) {
    test::TempDir dir;
    // Each level is union(deeper, sphere): a binary chain 100,000 operations high.
    write_text(dir.file("deep.csg"), nested(100000, "union()", "cube(size = [1, 1, 1]);", "sphere(r = 0.5);\n"));
    std::string out;
    int rc = test::run_command(
        render_cmd(dir.file("deep.csg") + " -o " + dir.file("deep.png") + " --size 32x24 --stats --no-optimize"), &out);
    ASSERT_EQ(rc, 0) << out.substr(0, 2000);
    EXPECT_NE(out.find("tree height     100000\n"), std::string::npos) << out.substr(0, 2000);
    EXPECT_TRUE(fs::exists(dir.file("deep.png")));
    // The optimizer rebalances the same chain to logarithmic height (forced: a frame this small
    // would not pay for it, optimizer/one_shot.h).
    rc = test::run_command(render_cmd(dir.file("deep.csg") + " -o " + dir.file("opt.png") + " --size 32x24 --stats --optimize"), &out);
    ASSERT_EQ(rc, 0) << out.substr(0, 2000);
    size_t at = out.find("tree height");
    ASSERT_NE(at, std::string::npos);
    EXPECT_LT(std::stoi(out.substr(at + 11)), 64) << out;
}

TEST(RenderCli, HundredThousandNestedDifferencesUseTheWholeStack) {
    test::TempDir dir;
    // difference(deeper, small sphere) nested: the traversal needs one frame per level.
    write_text(dir.file("deep.csg"),
               nested(100000, "difference()", "cube(size = [4, 4, 4], center = true);", "sphere(r = 0.01);\n"));
    std::string out;
    int rc = test::run_command(
        render_cmd(dir.file("deep.csg") + " --depth " + dir.file("d.pfm") + " --size 16x12 --stats --no-optimize"), &out);
    ASSERT_EQ(rc, 0) << out.substr(0, 2000);
    EXPECT_NE(out.find("max stack depth 100000"), std::string::npos) << out.substr(0, 2000);
    PfmImage depth;
    ASSERT_TRUE(read_pfm(dir.file("d.pfm"), depth).ok);
    size_t hits = 0;
    for (float d : depth.data) hits += std::isfinite(d);
    EXPECT_GT(hits, 0u);
}

}  // namespace
}  // namespace csgray
