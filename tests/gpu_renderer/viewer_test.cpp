// `csgray view` under a virtual X server (xvfb-run, Mesa llvmpipe behind GLX, so the CPU tracer
// draws unless --renderer gpu): a scripted screenshot shows the model and the ground grid, and
// the grid is hidden where the traced surface is in front of it (the depth the traced pass
// writes is the rasterizer's depth); a scripted pick names the primitive that `csgray render
// --ids` shows at the same pixel, on both tracers.
#include <gtest/gtest.h>
#include <png.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>

#include "core/frame_io.h"
#include "gpu_test_support.h"
#include "test_helpers.h"
#include "viewer_test_support.h"

namespace csgray {
namespace {

using test::read_png_rgb;
using test::Rgb;
using test::run_under_xvfb;
using test::xvfb_prefix;

struct ShotCounts {
    size_t model = 0, grid = 0;
    size_t grid_over_model = 0;  // grid pixels inside the model's silhouette
};

// Renders a magenta slab (the box from z0 to z1, 20 x 20 centered on the origin) with the viewer
// and classifies the screenshot's pixels.
ShotCounts slab_screenshot(double z0, double z1, std::string& out) {
    test::TempDir dir;
    std::ofstream(dir.file("slab.csg")) << "color([1, 0, 1, 1]) {\n  multmatrix([[20, 0, 0, -10], [0, 20, 0, -10], [0, 0, "
                                        << z1 - z0 << ", " << z0 << "], [0, 0, 0, 1]]) {\n    cube(size = [1, 1, 1]);\n  }\n}\n";
    ShotCounts n;
    int rc = run_under_xvfb(test::csgray_binary() + " view " + dir.file("slab.csg") +
                                   " --size 320x240 --frames 2 --screenshot " + dir.file("shot.png"),
                               &out);
    int w = 0, h = 0;
    std::vector<Rgb> px;
    EXPECT_EQ(rc, 0) << out;
    if (rc != 0 || !read_png_rgb(dir.file("shot.png"), w, h, px)) {
        ADD_FAILURE() << "no screenshot: " << out;
        return n;
    }
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 240);
    auto model = [](Rgb c) { return c.g < 40 && c.r > 40 && std::abs(c.r - c.b) < 12; };
    auto grid = [](Rgb c) { return std::abs(c.r - c.g) < 8 && std::abs(c.g - c.b) < 8 && c.r > 90 && c.r < 190; };
    for (int y = 0; y < h; ++y) {
        int first = -1, last = -1;
        for (int x = 0; x < w; ++x) {
            Rgb c = px[size_t(y) * w + x];
            n.grid += grid(c);
            if (!model(c)) continue;
            ++n.model;
            if (first < 0) first = x;
            last = x;
        }
        // A box's silhouette is convex: every pixel between a row's first and last model pixel
        // is the model, unless a line was drawn in front of it. (The z axis rightly shows in
        // front of the top face's far part, so only the grid's color counts.)
        for (int x = first + 1; first >= 0 && x < last; ++x) n.grid_over_model += grid(px[size_t(y) * w + x]);
    }
    std::printf("slab z %g..%g: %zu model pixels, %zu grid pixels, %zu of them over the model\n", z0, z1, n.model,
                n.grid, n.grid_over_model);
    return n;
}

TEST(GpuViewer, ScreenshotShowsTheModelAndTheGridOccludedByIt) {
    SKIP_WITHOUT_XVFB();
    std::string out;
    // Above the grid plane: the grid under its footprint and behind it is hidden; none of it
    // may show over the slab.
    ShotCounts above = slab_screenshot(0.5, 10.5, out);
    EXPECT_GT(above.model, 320u * 240u / 20) << "the model is missing";
    EXPECT_GT(above.grid, 200u) << "the grid is missing";
    EXPECT_EQ(above.grid_over_model, 0u) << "grid drawn over the model";
    // Through the grid plane: the grid in front of the slab's lower half must show over it, so
    // the depth test really compares (a model that always won would pass the first check too).
    ShotCounts through = slab_screenshot(-5, 5, out);
    EXPECT_GT(through.model, 320u * 240u / 20);
    EXPECT_GT(through.grid_over_model, 50u) << "the grid in front of the model is hidden";
}

// Both tracers: the CPU one (what llvmpipe gets by default) and the GL compute shader (forced:
// on llvmpipe the one test of the viewer's GPU path).
void expect_picks(const char* tracer) {
    test::TempDir dir;
    std::ofstream(dir.file("two.csg")) << "cube(size = [10, 10, 10], center = true);\n"
                                          "multmatrix([[1, 0, 0, 20], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
                                          "  sphere($fn = 0, $fa = 12, $fs = 2, r = 6);\n"
                                          "}\n";
    std::string model = dir.file("two.csg"), out;
    // Where each primitive is, by the CPU renderer's id image of the same default view.
    ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + model + " --size 320x240 --ids " +
                                    dir.file("ids.pfm"),
                                &out),
              0)
        << out;
    PfmImage ids;
    ASSERT_TRUE(read_pfm(dir.file("ids.pfm"), ids).ok);
    // For each id, a pixel whose 7x7 neighbourhood is all that id (away from edges).
    int pick[2][2] = {{-1, -1}, {-1, -1}};
    for (int y = 3; y + 3 < ids.height; ++y)
        for (int x = 3; x + 3 < ids.width; ++x) {
            int id = int(ids.data[size_t(y) * ids.width + x]);
            if (id < 0 || id > 1 || pick[id][0] >= 0) continue;
            bool solid = true;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) solid &= int(ids.data[size_t(y + dy) * ids.width + x + dx]) == id;
            if (solid) pick[id][0] = x, pick[id][1] = y;
        }
    ASSERT_GE(pick[0][0], 0);
    ASSERT_GE(pick[1][0], 0);
    std::string p0 = std::to_string(pick[0][0]) + "," + std::to_string(pick[0][1]);
    std::string p1 = std::to_string(pick[1][0]) + "," + std::to_string(pick[1][1]);
    {
        int rc = run_under_xvfb(test::csgray_binary() + " view " + model + " --renderer " + tracer +
                                    " --size 320x240 --frames 1 --pick " + p0 + " --pick " + p1 + " --pick 0,0",
                                &out);
        ASSERT_EQ(rc, 0) << out;
        EXPECT_NE(out.find(std::string("tracing on the ") + (tracer[0] == 'c' ? "CPU" : "GPU")), std::string::npos) << out;
        EXPECT_TRUE(std::regex_search(out, std::regex("pick " + p0 + ": primitive 0 \\(cube\\) at .*two\\.csg:1:"))) << out;
        EXPECT_TRUE(std::regex_search(out, std::regex("pick " + p1 + ": primitive 1 \\(sphere\\) at .*two\\.csg:3:")))
            << out;
        EXPECT_NE(out.find("pick 0,0: background"), std::string::npos) << out;
    }
}

TEST(GpuViewer, PickNamesThePrimitiveUnderThePixel) {
    SKIP_WITHOUT_XVFB();
    expect_picks("cpu");
}

TEST(GpuViewer, TheGlTracerPicksTooWhenForced) {
    SKIP_WITHOUT_XVFB();
    expect_picks("gpu");
}

// `view --camera` starts where `render --camera` looks: picks at pixels chosen from render's id
// image of that camera name the same primitives, and at least one of those pixels shows
// something else in the default view, so a viewer that ignored --camera would fail.
TEST(GpuViewer, StartsFromOpenscadsCameraLikeRender) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    std::ofstream(dir.file("two.csg")) << "cube(size = [10, 10, 10], center = true);\n"
                                          "multmatrix([[1, 0, 0, 20], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
                                          "  sphere($fn = 0, $fa = 12, $fs = 2, r = 6);\n"
                                          "}\n";
    const std::string model = dir.file("two.csg"), camera = " --camera=60,45,30,10,0,0";
    std::string out;
    auto ids_of = [&](const std::string& flags, const std::string& name, PfmImage& ids) {
        ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + model + " --size 320x240" + flags + " --ids " +
                                        dir.file(name),
                                    &out),
                  0)
            << out;
        ASSERT_TRUE(read_pfm(dir.file(name), ids).ok);
    };
    PfmImage seen, fitted;
    ids_of(camera, "camera.pfm", seen);
    ids_of("", "default.pfm", fitted);
    // Per id, the first pixel (row-major) whose 7x7 neighbourhood is all that id.
    std::vector<std::pair<int, int>> picks;
    std::vector<int> expected;
    for (int want : {0, 1, -1}) {
        for (int y = 3, found = 0; !found && y + 3 < seen.height; ++y)
            for (int x = 3; !found && x + 3 < seen.width; ++x) {
                bool solid = true;
                for (int dy = -3; dy <= 3; ++dy)
                    for (int dx = -3; dx <= 3; ++dx) solid &= int(seen.data[size_t(y + dy) * seen.width + x + dx]) == want;
                if (solid) picks.push_back({x, y}), expected.push_back(want), found = 1;
            }
    }
    ASSERT_EQ(picks.size(), 3u) << "the camera should show both primitives and background";
    int differ = 0;
    std::string flags;
    for (auto [x, y] : picks) {
        differ += int(fitted.data[size_t(y) * fitted.width + x]) != int(seen.data[size_t(y) * seen.width + x]);
        flags += " --pick " + std::to_string(x) + "," + std::to_string(y);
    }
    ASSERT_GT(differ, 0) << "pick pixels that tell the two views apart";
    ASSERT_EQ(run_under_xvfb(test::csgray_binary() + " view " + model + " --size 320x240 --frames 1" + camera + flags, &out), 0)
        << out;
    for (size_t i = 0; i < picks.size(); ++i) {
        std::string at = "pick " + std::to_string(picks[i].first) + "," + std::to_string(picks[i].second) + ": ";
        std::string want = expected[i] < 0 ? at + "background" : at + "primitive " + std::to_string(expected[i]) + " ";
        EXPECT_NE(out.find(want), std::string::npos) << want << "\n" << out;
    }
    // Flag errors come before any window: no X server is needed to refuse them.
    EXPECT_NE(test::run_command(test::csgray_binary() + " view " + model + " --projection=q --frames 1", &out), 0);
    EXPECT_NE(out.find("--projection expects"), std::string::npos) << out;
}

TEST(GpuViewer, ReloadsOnChangeAndKeepsTheLastGoodModelOnABrokenSave) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    std::string model = dir.file("live.csg"), log = dir.file("log.txt");
    std::ofstream(model) << "cube(size = [1, 1, 1]);\n";
    // The viewer runs (many small frames) while the script edits the file, each step waiting
    // for the viewer's reaction in its output; then the script ends the viewer it started (by
    // the pid the viewer's shell wrote, so xvfb-run sees its child exit and stops its server).
    std::ofstream(dir.file("edit.sh"))
        << "set -u\n"
        << "log=" << log << "\nmodel=" << model << "\n"
        << "wait_for() { for i in $(seq 300); do grep -q \"$1\" \"$log\" && return 0; sleep 0.1; done; "
        << "echo \"timed out waiting for: $1\"; cat \"$log\"; kill \"$(cat " << dir.file("pid") << ")\"; exit 1; }\n"
        << xvfb_prefix() << "sh -c 'echo $$ > " << dir.file("pid") << "; exec " << test::csgray_binary() << " view "
        << model << " --size 64x48 --frames 100000000' > \"$log\" 2>&1 &\n"
        << "job=$!\n"
        << "wait_for '1 primitives'\n"
        << "printf 'cube(size = [1, 1, 1]);\\nsphere(r = ;\\n' > \"$model\"\n"
        << "wait_for 'live.csg:2'\n"
        << "printf 'cube(size = [1, 1, 1]);\\nsphere(r = 2);\\n' > \"$model\"\n"
        << "wait_for 'reloaded in'\n"
        << "kill \"$(cat " << dir.file("pid") << ")\"; wait $job\n"
        << "cat \"$log\"\n";
    std::string out;
    int rc = test::run_command("bash " + dir.file("edit.sh"), &out);
    EXPECT_EQ(rc, 0) << out;
    std::printf("%s", out.c_str());
    // The broken save was reported with its location, and the good one loaded after it.
    EXPECT_NE(out.find("live.csg:2"), std::string::npos) << out;
    EXPECT_LT(out.find("live.csg:2"), out.find("2 primitives")) << out;
    // Once the good save is on screen the viewer says how long that took since the save (the
    // broken one is never "reloaded").
    const size_t reloaded = out.find("reloaded in ");
    ASSERT_NE(reloaded, std::string::npos) << out;
    EXPECT_GT(reloaded, out.find("2 primitives")) << out;
    const double seconds = std::atof(out.c_str() + reloaded + 12);
    EXPECT_GE(seconds, 0.0) << out;
    EXPECT_LT(seconds, 30.0) << out;
}

TEST(GpuViewer, SatellitesMoveWhenAnimatedAndThePlanetStays) {
    SKIP_WITHOUT_XVFB();
    test::TempDir dir;
    std::string out;
    // Frame 1 and frame 30 of the same animation: the satellites have moved on their orbits.
    for (const char* frames : {"1", "30"}) {
        int rc = run_under_xvfb(test::csgray_binary() + " view satellites-a --animate --speed 3000 --size 240x180 --frames " +
                                    frames + " --screenshot " + dir.file(std::string("f") + frames + ".png"),
                                &out);
        ASSERT_EQ(rc, 0) << out;
    }
    int w = 0, h = 0, w2 = 0, h2 = 0;
    std::vector<Rgb> a, b;
    ASSERT_TRUE(read_png_rgb(dir.file("f1.png"), w, h, a));
    ASSERT_TRUE(read_png_rgb(dir.file("f30.png"), w2, h2, b));
    ASSERT_EQ(w, w2);
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += a[i].r != b[i].r || a[i].g != b[i].g || a[i].b != b[i].b;
    EXPECT_GT(differ, a.size() / 200) << "the satellites did not move";
    // The planet (object 0, at the center of the fitted view) does not move.
    const Rgb& ca = a[size_t(h / 2) * w + w / 2];
    const Rgb& cb = b[size_t(h / 2) * w + w / 2];
    EXPECT_EQ(ca.r, cb.r);
    EXPECT_EQ(ca.g, cb.g);
    EXPECT_EQ(ca.b, cb.b);
}

TEST(GpuViewer, ReportsAMissingDisplayInsteadOfCrashing) {
    std::string out;
    int rc = test::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + test::csgray_binary() + " view " +
                                   test::source_path("examples/openscad/CSG.csg") + " --frames 1",
                               &out);
    EXPECT_EQ(rc, 2) << out;  // README's exit codes: the work could not be done
    EXPECT_NE(out.find("cannot open a window"), std::string::npos) << out;
}

}  // namespace
}  // namespace csgray
