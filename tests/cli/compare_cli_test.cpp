// `csgray compare` end to end through the real binary: an edit that moves a hole by 1% of the
// model's size is found (exit 1) and an unchanged copy is not (exit 0); renderers agree on a
// bundled OpenSCAD example, openscad's own mesh included; the report opens in headless
// Chromium with every image loaded. Tests needing openscad or chromium skip without them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "compare/png_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using test::read_file;
using test::write_file;

bool have(const std::string& program) { return test::run_command("command -v " + program) == 0; }

// A 40 x 40 x 10 plate with a through hole of radius 6 at (hole_x, 20).
std::string plate(double hole_x) {
    return "difference() {\n  cube(size = [40, 40, 10], center = false);\n  multmatrix([[1, 0, 0, " +
           std::to_string(hole_x) +
           "], [0, 1, 0, 20], [0, 0, 1, -1], [0, 0, 0, 1]])\n    cylinder($fn = 0, $fa = 12, $fs = 2, h = 12, r1 = 6, "
           "r2 = 6, center = false);\n}\n";
}

int compare(const std::string& args, std::string* out) {
    return test::run_command(test::csgray_binary() + " compare " + args, out);
}

TEST(CompareCli, AgainstFindsAHoleMovedByOnePercentOfTheSize) {
    test::TempDir dir;
    write_file(dir.file("a.csg"), plate(20));
    write_file(dir.file("same.csg"), plate(20));
    write_file(dir.file("moved.csg"), plate(20.4));  // 1% of the plate's 40
    std::string out;
    EXPECT_EQ(compare(dir.file("a.csg") + " --against " + dir.file("same.csg") + " --report " + dir.file("same"), &out), 0)
        << out;
    EXPECT_NE(out.find("agree: 1/1"), std::string::npos) << out;
    EXPECT_EQ(compare(dir.file("a.csg") + " --against " + dir.file("moved.csg") + " --report " + dir.file("moved"), &out), 1)
        << out;
    EXPECT_NE(out.find("DIFFER"), std::string::npos) << out;
    nlohmann::json j = nlohmann::json::parse(read_file(dir.file("moved/report.json")));
    const auto& pair = j["pairs"][0];
    EXPECT_EQ(pair["a"], "cpu:A");
    EXPECT_EQ(pair["b"], "cpu:B");
    EXPECT_EQ(pair["within_tolerance"], false);
    // The hole's wall moved: a real depth difference, on far more pixels than rounding gives.
    EXPECT_GT(pair["depth_outliers"].get<int>(), 200);
    EXPECT_GT(pair["depth_error"]["max"].get<double>(), 1e-3);
}

TEST(CompareCli, CpuOracleAndOpenScadAgreeOnABundledExample) {
    if (!have("openscad")) GTEST_SKIP() << "openscad is not installed (apt-get install openscad)";
    test::TempDir dir;
    std::string out;
    int rc = compare(test::source_path("examples/openscad/CSG.csg") + " --renderers cpu,oracle,openscad --size 160x120 --report " +
                         dir.file("r"),
                     &out);
    EXPECT_EQ(rc, 0) << out;
    nlohmann::json j = nlohmann::json::parse(read_file(dir.file("r/report.json")));
    ASSERT_EQ(j["pairs"].size(), 3u);
    for (const auto& p : j["pairs"]) {
        EXPECT_TRUE(p["within_tolerance"].get<bool>()) << p.dump(1);
        EXPECT_GT(p["both_hit_judged"].get<int>(), 1000);
        EXPECT_LE(p["depth_error"]["p99"].get<double>(), 1e-5) << p["a"] << " vs " << p["b"];
    }
}

TEST(CompareCli, BadArgumentsExitTwoAndWriteNoReport) {
    test::TempDir dir;
    write_file(dir.file("a.csg"), plate(20));
    std::string out;
    // A wrong --renderers is the command line's fault (exit 3); a broken model is a failure (2).
    EXPECT_EQ(compare(dir.file("a.csg") + " --renderers cpu,nonesuch --report " + dir.file("r"), &out), 3) << out;
    EXPECT_NE(out.find("nonesuch"), std::string::npos) << out;
    EXPECT_EQ(compare(dir.file("a.csg") + " --renderers cpu --report " + dir.file("r"), &out), 3) << out;
    write_file(dir.file("broken.csg"), "difference() {\n  cube(size = [1, 1, 1]);\n");
    EXPECT_EQ(compare(dir.file("broken.csg") + " --report " + dir.file("r"), &out), 2) << out;
    EXPECT_NE(out.find("broken.csg:"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("r")));
}

TEST(CompareCli, UnavailableRendererIsSkippedOnlyWhenAskedAndCameraFlagsApply) {
    test::TempDir dir;
    write_file(dir.file("a.csg"), plate(20));
    const std::string base = dir.file("a.csg") + " --renderers cpu,oracle,openscad --openscad " + dir.file("no-such-openscad") +
                             " --camera=100,-100,80,20,20,5 --imgsize=64,48 --report ";
    std::string out;
    EXPECT_EQ(compare(base + dir.file("strict"), &out), 2) << out;
    EXPECT_NE(out.find("no-such-openscad"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir.file("strict")));
    ASSERT_EQ(compare(base + dir.file("lenient") + " --skip-unavailable", &out), 0) << out;
    nlohmann::json j = nlohmann::json::parse(read_file(dir.file("lenient/report.json")));
    ASSERT_EQ(j["skipped"].size(), 1u);
    EXPECT_EQ(j["skipped"][0].get<std::string>().rfind("openscad: ", 0), 0u) << j["skipped"];
    EXPECT_EQ(j["pairs"].size(), 1u);
    EXPECT_EQ(j["size"], nlohmann::json::array({64, 48}));
    EXPECT_NEAR(j["camera"]["eye"][0].get<double>(), 100, 1e-9);
    EXPECT_NEAR(j["camera"]["eye"][2].get<double>(), 80, 1e-9);
    EXPECT_NEAR(j["camera"]["target"][1].get<double>(), 20, 1e-9);
}

// Chromium's headless startup takes 1-3 s; one page load checks every image.
TEST(CompareCli, ReportOpensInHeadlessChromiumWithEveryImage) {
    if (!have("chromium")) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
    test::TempDir dir;
    write_file(dir.file("a.csg"), plate(20));
    write_file(dir.file("moved.csg"), plate(20.4));
    std::string out;
    ASSERT_EQ(compare(dir.file("a.csg") + " --against " + dir.file("moved.csg") + " --size 120x90 --report " + dir.file("r"), &out), 1)
        << out;
    std::string html = read_file(dir.file("r/index.html"));
    size_t imgs = 0;
    for (size_t at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1)) ++imgs;
    ASSERT_GT(imgs, 4u);
    // The page's own script counts images that decoded (naturalWidth > 0) into body attributes.
    std::string cmd = "HOME=" + dir.path() + " timeout 60 chromium --headless --no-sandbox --disable-gpu " +
                      "--user-data-dir=" + dir.file("profile") + " --virtual-time-budget=5000 --dump-dom file://" +
                      dir.file("r/index.html") + " 2>/dev/null";
    std::string dom;
    ASSERT_EQ(test::run_command(cmd, &dom), 0) << dom;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-images-loaded=\"(\\d+)\" data-images-total=\"(\\d+)\"")))
        << dom.substr(0, 2000);
    EXPECT_EQ(std::stoul(m[2]), imgs);
    EXPECT_EQ(std::stoul(m[1]), imgs) << "some images did not load";

    // And the page a person sees is not blank: the screenshot holds more than background white.
    std::string shot = dir.file("shot.png");
    ASSERT_EQ(test::run_command("HOME=" + dir.path() + " timeout 60 chromium --headless --no-sandbox --disable-gpu --user-data-dir=" +
                                    dir.file("profile") + " --hide-scrollbars --window-size=1000,900 --screenshot=" + shot +
                                    " file://" + dir.file("r/index.html") + " 2>/dev/null"),
              0);
    compare::RgbImage img;
    ASSERT_TRUE(compare::read_png_rgb(shot, img).ok);
    size_t colored = 0;
    for (const Rgb8& p : img.pixels) colored += std::abs(int(p.r) - int(p.b)) > 60;  // the yellow renders, red text
    EXPECT_GT(colored, 2000u);
}

}  // namespace
}  // namespace csgray
