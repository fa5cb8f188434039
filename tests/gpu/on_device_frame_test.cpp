// The GPU's on-device frame path (GpuFrameTracer: rays made, traced and shaded by the device, one
// image read back; what `bench --renderer gpu` times) against its batch path (GpuRenderer::trace
// under FrameRenderer: the CPU's rays, hits back, shaded on the CPU). Both run the same float
// kernel on the same device, so they differ only where the rays do: core/camera.h makes them in
// double and the batch path rounds them to float, view_main.comp makes them in float. Such a
// last-bit difference flips a pixel only on a silhouette, a grazing ray or coincident faces, and
// moves a shaded channel by at most 1 (float against double shading, both rounded half up).
// Bar: hit or miss agree on >= 99.5% of pixels; the colour is the same byte for byte on >= 99% of
// them (a rounding slip, e.g. truncating instead of rounding half up, leaves ~85%) and within 1
// per channel on >= 99.5%; the background (a gradient here) is the same on every pixel both miss.
// On llvmpipe at these sizes: all hit/miss agree, at most 2 pixels a scene off by 1.
// No skip: CI has Mesa llvmpipe through EGL, and a machine without any GL context fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/render_frame.h"
#include "gpu_renderer/gpu_frame_tracer.h"
#include "gpu_renderer/gpu_renderer.h"
#include "pipeline/model.h"
#include "pipeline/paper_scenes.h"
#include "test_helpers.h"

namespace csgray {
namespace {

struct Agreement {
    size_t pixels = 0, same_hit = 0, same_color = 0, close_color = 0, both_miss = 0, same_background = 0, hits = 0;
    int worst = 0;  // largest channel difference where both hit
};

Agreement compare(const Frame& batch, const DeviceImage& device) {
    Agreement a;
    a.pixels = batch.color.size();
    for (size_t i = 0; i < a.pixels; ++i) {
        const bool bh = std::isfinite(batch.depth[i]), dh = device.hit(i);
        const Rgb8 b = batch.color[i], d = device.color(i);
        const int diff = std::max({std::abs(b.r - d.r), std::abs(b.g - d.g), std::abs(b.b - d.b)});
        a.same_hit += bh == dh;
        a.hits += bh;
        a.close_color += diff <= 1;
        a.same_color += diff == 0;
        if (bh && dh) a.worst = std::max(a.worst, diff);
        if (!bh && !dh) {
            ++a.both_miss;
            a.same_background += diff == 0;
        }
    }
    return a;
}

// Both paths over `scene` from `camera`, after `motion` when it is not empty.
Agreement both_paths(const FlatScene& scene, const Camera& camera, int w, int h, const Look& look,
                     const std::vector<Affine>& motion = {}) {
    std::unique_ptr<GpuRenderer> batch;
    Status st = GpuRenderer::create(scene, {}, batch);
    EXPECT_TRUE(st.ok) << "no GL context (CI has llvmpipe): " << st.to_string();
    if (!st.ok) return {};
    if (!motion.empty()) {
        EXPECT_TRUE(batch->set_object_transforms(motion).ok);
    }
    FrameRenderer frames;
    TraceStats stats;
    EXPECT_TRUE(frames.render(*batch, scene, camera, w, h, stats, look).ok);
    batch.reset();

    std::unique_ptr<GpuFrameTracer> device;
    st = GpuFrameTracer::create(scene, {}, device);
    EXPECT_TRUE(st.ok) << st.to_string();
    if (!st.ok) return {};
    if (!motion.empty()) {
        EXPECT_TRUE(device->set_object_transforms(motion).ok);
    }
    DeviceImage image;
    TraceStats device_stats;
    EXPECT_TRUE(device->render(camera, w, h, look, image, device_stats).ok);
    EXPECT_EQ(device_stats.rays, uint64_t(w) * uint64_t(h));
    return compare(frames.frame(), image);
}

void expect_agreement(const Agreement& a, const std::string& what) {
    std::printf("%s: %zu pixels, %zu hit; hit/miss agree %zu, colour equal %zu, within 1 %zu, worst %d; background %zu/%zu\n",
                what.c_str(), a.pixels, a.hits, a.same_hit, a.same_color, a.close_color, a.worst, a.same_background, a.both_miss);
    ASSERT_GT(a.pixels, 0u) << what;
    EXPECT_GT(a.hits, a.pixels / 20) << what << ": the view should show the model";
    EXPECT_GT(a.both_miss, 0u) << what << ": the view should show some background";
    EXPECT_GE(double(a.same_hit), 0.995 * double(a.pixels)) << what;
    EXPECT_GE(double(a.same_color), 0.99 * double(a.pixels)) << what;
    EXPECT_GE(double(a.close_color), 0.995 * double(a.pixels)) << what;
    EXPECT_EQ(a.same_background, a.both_miss) << what;
}

Look gradient_look() {
    Look look;  // a vertical gradient, so the device's background rows are checked too
    look.background = {200, 40, 10};
    look.background_bottom = {10, 120, 250};
    return look;
}

pipeline::Model load_model(const std::string& path, bool objects = false) {
    pipeline::LoadOptions options;
    options.flatten.root_operands_as_objects = objects;
    pipeline::Model model;
    Status st = pipeline::load(path, options, model);
    EXPECT_TRUE(st.ok) << path << ": " << st.to_string();
    return model;
}

TEST(GpuOnDeviceFrame, MatchesTheBatchPathOnExamples) {
    const int w = 96, h = 72;
    for (const char* name : {"CSG.csg", "CSG-modules.csg", "example002.csg", "logo.csg"}) {
        pipeline::Model model = load_model(test::source_path(std::string("examples/openscad/") + name));
        Camera camera = fit_camera(model.scene.bounds, w, h);
        expect_agreement(both_paths(model.scene, camera, w, h, gradient_look()), name);
    }
}

TEST(GpuOnDeviceFrame, MatchesTheBatchPathOrthographicAndPlainLook) {
    const int w = 80, h = 60;
    pipeline::Model model = load_model(test::source_path("examples/openscad/example002.csg"));
    Camera camera = fit_camera(model.scene.bounds, w, h);
    camera.projection = Projection::Orthographic;
    Look look = gradient_look();
    look.cut_faces = false;  // FreeCAD's look: cut faces in the base colour
    look.object_colors = false;
    expect_agreement(both_paths(model.scene, camera, w, h, look), "example002 orthographic");
}

TEST(GpuOnDeviceFrame, MatchesTheBatchPathOnPaperScenes) {
    const int w = 64, h = 48;
    for (const char* name : {"cheese-a", "city-a"}) {
        pipeline::Model model = load_model(name);
        Camera camera = fit_camera(model.scene.bounds, w, h);
        expect_agreement(both_paths(model.scene, camera, w, h, gradient_look()), name);
    }
}

TEST(GpuOnDeviceFrame, MatchesTheBatchPathWhileSatellitesMove) {
    const int w = 64, h = 48;
    pipeline::Model model = load_model("satellites-a", /*objects=*/true);
    ASSERT_FALSE(model.satellites.orbits.empty());
    auto motion = pipeline::satellite_motion(model.satellites, model.scene.objects.size(), 600.0);
    Camera camera = fit_camera(model.scene.bounds, w, h);
    expect_agreement(both_paths(model.scene, camera, w, h, gradient_look(), motion), "satellites-a moved");
}

TEST(GpuOnDeviceFrame, RefusesATreeTooDeepForTheStack) {
    FlatScene scene;
    scene.stack_bound = 100000;  // far beyond kMaxGpuStack: refused before any device work
    std::unique_ptr<GpuFrameTracer> device;
    Status st = GpuFrameTracer::create(scene, {}, device);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("--renderer cpu"), std::string::npos) << st.to_string();
}

TEST(GpuOnDeviceFrame, BenchJsonTimesBothPaths) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), "difference() { cube(size = [2, 2, 2], center = true); "
                                        "cylinder(h = 4, r1 = 0.5, r2 = 0.5, center = true); }\n");
    std::string out;
    // The JSON into a file: run_command mixes stderr (bench's progress) into its output.
    ASSERT_EQ(test::run_command("(" + test::csgray_binary() + " bench " + dir.file("m.csg") +
                                    " --renderer gpu --size 48x36 --frames 2 --warmup 1 --json > " + dir.file("b.json") +
                                    " 2>/dev/null)",
                                &out),
              0)
        << out;
    out = test::read_file(dir.file("b.json"));
    nlohmann::json rows = nlohmann::json::parse(out, nullptr, false);
    ASSERT_TRUE(rows.is_array() && rows.size() == 2) << out;
    std::vector<std::string> paths;
    for (const auto& r : rows) {
        paths.push_back(r.value("path", ""));
        EXPECT_EQ(r.value("renderer", ""), "gpu") << r.dump();
        EXPECT_GT(r.value("median_ms", 0.0), 0.0) << r.dump();
        EXPECT_GT(r.value("fps", 0.0), 0.0) << r.dump();
        EXPECT_GT(r.value("mrays_per_s", 0.0), 0.0) << r.dump();
        EXPECT_GT(r.value("hit_fraction", 0.0), 0.1) << r.dump();
        // The same model and camera orbit: the same pixels covered, to a few edge pixels.
        EXPECT_NEAR(r.value("hit_fraction", 0.0), rows[0].value("hit_fraction", 0.0), 0.02) << out;
    }
    EXPECT_EQ(paths, (std::vector<std::string>{"batch", "on-device"})) << out;

    // The table names both rows too.
    ASSERT_EQ(test::run_command("(" + test::csgray_binary() + " bench " + dir.file("m.csg") +
                                    " --renderer gpu --size 16x12 --frames 1 --warmup 0 > " + dir.file("b.txt") +
                                    " 2>/dev/null)",
                                &out),
              0)
        << out;
    out = test::read_file(dir.file("b.txt"));
    EXPECT_NE(out.find("| gpu | batch |"), std::string::npos) << out;
    EXPECT_NE(out.find("| gpu | on-device |"), std::string::npos) << out;
}

}  // namespace
}  // namespace csgray
