// The POV-Ray writer: the scene POV-Ray renders from it is the image csgray renders, pixel for
// pixel up to edge sampling, which checks the axis swap, the matrices, the camera and shading.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "cpu_reference/embree_renderer.h"
#include "core/camera.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "exporters/povray/pov_writer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// Binary PPM (P6, maxval 255), as `povray +FP` writes it, comment lines included.
bool read_ppm(const std::string& path, int& w, int& h, std::vector<uint8_t>& rgb) {
    std::ifstream in(path, std::ios::binary);
    auto next_token = [&]() {
        std::string token;
        while (in && token.empty()) {
            int c = in.get();
            if (c == '#') {
                std::string comment;
                std::getline(in, comment);
            } else if (c != EOF && !std::isspace(c)) {
                token += char(c);
                while (in && !std::isspace(in.peek()) && in.peek() != EOF) token += char(in.get());
            }
        }
        return token;
    };
    if (next_token() != "P6") return false;
    w = std::atoi(next_token().c_str());
    h = std::atoi(next_token().c_str());
    if (next_token() != "255" || w <= 0 || h <= 0) return false;
    in.get();  // the single whitespace before the pixels
    rgb.resize(size_t(w) * h * 3);
    in.read(reinterpret_cast<char*>(rgb.data()), std::streamsize(rgb.size()));
    return bool(in);
}

Tree sample_scene(uint64_t seed) {
    test::RandomTreeOptions o;
    o.min_leaves = 6;
    o.max_leaves = 12;
    return test::random_tree(seed, o);
}

TEST(PovWriter, WritesTheCameraAndOnePrimitivePerLeaf) {
    const Tree t = sample_scene(2);
    exporters::PovOptions o;
    o.camera = fit_camera(flatten(t).bounds, 320, 240);
    std::string text;
    ASSERT_TRUE(exporters::write_pov_text(t, o, text).ok);
    EXPECT_NE(text.find("#version 3.7;"), std::string::npos);
    EXPECT_NE(text.find("camera {"), std::string::npos);
    EXPECT_NE(text.find("light_source {"), std::string::npos);
    size_t matrices = 0;
    for (size_t at = text.find("matrix <"); at != std::string::npos; at = text.find("matrix <", at + 1)) ++matrices;
    EXPECT_EQ(matrices, t.primitives.size());
}

// csgray's CPU renderer and POV-Ray, from the written scene, draw the same picture.
void expect_povray_renders_like_csgray(const Tree& tree, const std::string& label) {
    test::TempDir dir;
    const int w = 96, h = 72;
    const FlatScene scene = flatten(tree);
    const Camera cam = fit_camera(scene.bounds, w, h);
    EmbreeRenderer renderer(scene);
    TraceStats stats;
    const Frame frame = test::traced_frame(renderer, scene, cam, w, h, stats);

    exporters::PovOptions o;
    o.camera = cam, o.width = w, o.height = h;
    ASSERT_TRUE(exporters::write_pov_file(dir.file("s.pov"), tree, o).ok);
    std::string out;
    ASSERT_EQ(test::run_command("cd " + dir.path() + " && povray -D -GA +W" + std::to_string(w) + " +H" + std::to_string(h) +
                                    " File_Gamma=1.0 -A +FP +Os.ppm s.pov",
                                &out),
              0)
        << out;
    int pw = 0, ph = 0;
    std::vector<uint8_t> rgb;
    ASSERT_TRUE(read_ppm(dir.file("s.ppm"), pw, ph, rgb)) << out;
    ASSERT_EQ(pw, w);
    ASSERT_EQ(ph, h);
    size_t close = 0, object = 0;
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        const Rgb8 c = frame.color[i];
        const int d = std::max({std::abs(c.r - rgb[3 * i]), std::abs(c.g - rgb[3 * i + 1]), std::abs(c.b - rgb[3 * i + 2])});
        close += d <= 6;
        object += frame.id[i] >= 0;
    }
    std::printf("%s: %zu of %d pixels agree with POV-Ray, %zu show the model\n", label.c_str(), close, w * h, object);
    EXPECT_GT(object, size_t(w) * h / 20) << label << ": the fitted view should show the model";
    // Silhouette and crease pixels may fall either way; everything else must agree.
    EXPECT_GE(double(close) / (w * h), 0.97) << label << ": " << close << " of " << w * h << " pixels agree";
}

TEST(PovWriter, PovRayRendersTheImageCsgrayRenders) {
    if (test::run_command("povray --version") != 0) GTEST_SKIP() << "povray is not installed";
    for (uint64_t seed : {2, 5, 9}) expect_povray_renders_like_csgray(sample_scene(seed), "seed " + std::to_string(seed));
}

// POV-Ray's torus circles its y axis, csgray's the local z axis: a wrong turn or tube radius
// shows at once. A thin ring, a fat one cut by a box, and a horn torus, non-uniformly scaled.
TEST(PovWriter, PovRayRendersToriLikeCsgray) {
    if (test::run_command("povray --version") != 0) GTEST_SKIP() << "povray is not installed";
    Tree tree;
    auto torus = [&](double minor, const Affine& a, uint32_t index) {
        Primitive p;
        p.kind = PrimitiveKind::Torus;
        p.torus_minor = minor;
        p.transform = a;
        p.input_index = index;
        p.has_color = true;
        p.color = {0.2f + 0.3f * float(index), 0.8f - 0.2f * float(index), 0.5f, 1};
        return tree.add_leaf(p);
    };
    Affine tilt;
    tilt.m = {{{1, 0, 0, 0}, {0, 0.8, -0.6, 0}, {0, 0.6, 0.8, 0}}};
    uint32_t thin = torus(0.08, Affine::translation({0, 0, 1.3}) * tilt * Affine::scaling({1.5, 1, 1}), 0);
    uint32_t fat = torus(0.45, Affine::scaling({1.2, 1.2, 0.8}), 1);
    Primitive cut;
    cut.kind = PrimitiveKind::Box;
    cut.transform = Affine::translation({0.3, -2, -1}) * Affine::scaling({2, 4, 2});
    cut.input_index = 2;
    uint32_t box = tree.add_leaf(cut);
    uint32_t horn = torus(1.0, Affine::translation({-2.6, 0, 0}) * tilt * Affine::scaling({0.7, 0.7, 0.7}), 3);
    tree.root = tree.add_operation(NodeKind::Union, {thin, tree.add_operation(NodeKind::Difference, {fat, box}), horn});
    expect_povray_renders_like_csgray(tree, "tori");
}

}  // namespace
}  // namespace csgray
