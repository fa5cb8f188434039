// FreeCAD's look against FreeCAD's own files: face_colors.py has freecadcmd build and save a
// document and stores the view-provider colours as FreeCAD 0.20/0.21 does (per-face
// DiffuseColor on a box, ShapeColor + Transparency on a sphere, nothing on a cylinder). The
// expected colours are the ones the script wrote, per face in FreeCAD's own face order; the
// expected shading is csgray's documented preview light (core/render_frame.h), re-derived here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/camera.h"
#include "core/flatten.h"
#include "core/surface_color.h"
#include "cpu_reference/embree_renderer.h"
#include "gpu_renderer/gpu_test_support.h"
#include "importers/freecad/fcstd_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

bool have_freecadcmd() { return test::run_command("command -v freecadcmd >/dev/null 2>&1") == 0; }

// One freecadcmd run for the suite (it takes about 2 s).
class FreecadLook : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!have_freecadcmd()) return;
        dir_ = new test::TempDir;
        std::string log;
        test::run_command("cd " + dir_->path() + " && HOME=" + dir_->path() + " CSGRAY_OUT=" + dir_->path() +
                              " timeout 120 freecadcmd " + test::source_path("tests/importers/freecad/face_colors.py") + " 2>&1",
                          &log);
        std::ifstream in(dir_->file("face_colors.json"));
        if (in) reference_ = new nlohmann::json(nlohmann::json::parse(in));
        else log_ = new std::string(log);
    }
    static void TearDownTestSuite() {
        delete dir_, delete reference_, delete log_;
        dir_ = nullptr, reference_ = nullptr, log_ = nullptr;
    }
    void SetUp() override {
        // CI has freecadcmd: this skips only on a machine without FreeCAD.
        if (!have_freecadcmd()) GTEST_SKIP() << "freecadcmd not installed (Debian: freecad-python3)";
        ASSERT_TRUE(reference_) << "face_colors.py wrote no reference:\n" << (log_ ? *log_ : "");
        Status st = freecad::read_fcstd_file(dir_->file("face_colors.FCStd"), tree_, &warnings_);
        ASSERT_TRUE(st.ok) << st.to_string();
    }
    const Primitive* leaf_of(const std::string& object) const {
        for (const Primitive& p : tree_.primitives)
            if (p.where.object == object) return &p;
        return nullptr;
    }
    static test::TempDir* dir_;
    static nlohmann::json* reference_;
    static std::string* log_;
    Tree tree_;
    Diagnostics warnings_;
};
test::TempDir* FreecadLook::dir_ = nullptr;
nlohmann::json* FreecadLook::reference_ = nullptr;
std::string* FreecadLook::log_ = nullptr;

Vec3 vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// Renders the document from `view` (towards the box's centre) and checks every pixel that lands
// well inside one of the box's faces: it shows that face's DiffuseColor, lit as the preview.
// Returns how many faces were seen with at least 50 such pixels.
int check_box_faces(const FlatScene& scene, const nlohmann::json& ref, Vec3 view, std::string& failures) {
    const Vec3 centre{5, 10, 15}, size{10, 20, 30};  // face_colors.py's box
    Camera camera;
    camera.target = centre;
    camera.eye = centre + normalize(view) * 150.0;
    camera.fov_degrees = 25;
    const int w = 160, h = 160;
    // OpenSCAD's preview light, fixed to the camera (core/render_frame.h): up - right - forward.
    const Vec3 f = normalize(camera.target - camera.eye), right = normalize(cross(f, camera.up)), up = cross(right, f);
    const Vec3 light = normalize(up - right - f);
    EmbreeRenderer renderer(scene);
    TraceStats stats;
    Frame frame = test::traced_frame(renderer, scene, camera, w, h, stats);
    int seen = 0;
    for (const auto& face : ref["faces"]) {
        const Vec3 c = vec(face["center"]), n = vec(face["normal"]);
        const Vec3 rgb = vec(face["color"]);
        int pixels = 0, wrong = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                if (!std::isfinite(frame.depth[i])) continue;
                const Ray r = camera.primary_ray(x, y, w, h);
                const Vec3 p = r.origin + r.direction * double(frame.depth[i]);
                if (std::fabs(dot(p - c, n)) > 1e-3) continue;
                const Vec3 d = p - c;
                const bool inside = (std::fabs(n.x) > 0.5 || std::fabs(d.x) < 0.4 * size.x) &&
                                    (std::fabs(n.y) > 0.5 || std::fabs(d.y) < 0.4 * size.y) &&
                                    (std::fabs(n.z) > 0.5 || std::fabs(d.z) < 0.4 * size.z);
                if (!inside) continue;
                ++pixels;
                const double k = 0.2 + std::fabs(dot(n, light));
                const Rgb8 got = frame.color[i];
                const double want[3] = {std::min(255.0, rgb.x * k), std::min(255.0, rgb.y * k), std::min(255.0, rgb.z * k)};
                const int have[3] = {got.r, got.g, got.b};
                bool ok = true;
                for (int ch = 0; ch < 3; ++ch) ok = ok && std::fabs(have[ch] - want[ch]) <= 1.01;
                if (!ok && wrong++ == 0)
                    failures += "face " + face["normal"].dump() + " pixel " + std::to_string(x) + "," + std::to_string(y) +
                                ": got " + std::to_string(have[0]) + " " + std::to_string(have[1]) + " " +
                                std::to_string(have[2]) + ", want " + std::to_string(want[0]) + " " + std::to_string(want[1]) +
                                " " + std::to_string(want[2]) + "\n";
            }
        if (pixels >= 50) ++seen;
        if (wrong) failures += "  " + std::to_string(wrong) + " of " + std::to_string(pixels) + " pixels wrong\n";
    }
    return seen;
}

TEST_F(FreecadLook, EachFaceShowsItsDiffuseColor) {
    FlatScene scene = flatten(tree_);
    std::string failures;
    // Two opposite views see all six faces, three each.
    EXPECT_EQ(check_box_faces(scene, *reference_, {-1, -1.4, 1.8}, failures), 3);
    EXPECT_EQ(check_box_faces(scene, *reference_, {1, 1.4, -1.8}, failures), 3);
    EXPECT_TRUE(failures.empty()) << failures;
}

TEST_F(FreecadLook, DefaultGreyAndTransparencyAsAlpha) {
    const nlohmann::json& ref = *reference_;
    const Primitive* plain = leaf_of("Plain");
    const Primitive* glass = leaf_of("Glass");
    ASSERT_TRUE(plain && glass);
    const Vec3 grey = vec(ref["plain_default"]) * (1.0 / 255);
    EXPECT_TRUE(plain->has_color);
    EXPECT_FLOAT_EQ(plain->color.r, float(grey.x));
    EXPECT_FLOAT_EQ(plain->color.g, float(grey.y));
    EXPECT_FLOAT_EQ(plain->color.b, float(grey.z));
    EXPECT_FLOAT_EQ(plain->color.a, 1.f);
    const Vec3 blue = vec(ref["glass"]["color"]) * (1.0 / 255);
    EXPECT_TRUE(glass->has_color);
    EXPECT_FLOAT_EQ(glass->color.r, float(blue.x));
    EXPECT_FLOAT_EQ(glass->color.g, float(blue.y));
    EXPECT_FLOAT_EQ(glass->color.b, float(blue.z));
    EXPECT_NEAR(glass->color.a, 1.0 - ref["glass"]["transparency"].get<double>() / 100, 1e-6);
}

TEST_F(FreecadLook, FaceColouredObjectIsItsStoredShape) {
    const Primitive* box = leaf_of("Box");
    ASSERT_TRUE(box);
    ASSERT_EQ(box->kind, PrimitiveKind::Mesh);
    const TriangleMesh& mesh = tree_.meshes[box->shape];
    EXPECT_EQ(mesh.triangle_colors.size(), mesh.triangles.size());
    // Six colours, each on the two triangles of its face.
    std::map<std::array<float, 3>, int> count;
    for (const Color& c : mesh.triangle_colors) ++count[{c.r, c.g, c.b}];
    EXPECT_EQ(count.size(), 6u);
    for (const auto& [c, n] : count) EXPECT_EQ(n, 2);
}

// The GPU batch path reports the triangle it hit too (GpuResult's face), so the same pixels get
// the same face colours as on the CPU; pixels on an edge between faces may differ in rounding.
TEST_F(FreecadLook, GpuHitsNameTheSameFaces) {
    CSGRAY_SKIP_WITHOUT_GPU();
    FlatScene scene = flatten(tree_);
    Camera camera;
    camera.target = {5, 10, 15};
    camera.eye = camera.target + normalize(Vec3{-1, -1.4, 1.8}) * 150.0;
    camera.fov_degrees = 25;
    std::vector<Ray> rays;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) rays.push_back(camera.primary_ray(x, y, 64, 64));
    EmbreeRenderer cpu(scene);
    std::unique_ptr<GpuRenderer> gpu;
    ASSERT_TRUE(GpuRenderer::create(scene, {}, gpu).ok);
    const std::vector<RayHit> a = test::trace_with(cpu, rays), b = test::trace_with(*gpu, rays);
    size_t faces = 0, differ = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        if (!a[i].hit() || !b[i].hit() || a[i].primitive != b[i].primitive) continue;
        EXPECT_EQ(a[i].face == kNoIndex, b[i].face == kNoIndex) << "pixel " << i;
        if (a[i].face == kNoIndex) continue;
        ++faces;
        const kernel::vec4 ca = surface_color(Look{}, scene, a[i]), cb = surface_color(Look{}, scene, b[i]);
        differ += ca.x != cb.x || ca.y != cb.y || ca.z != cb.z;
    }
    EXPECT_GT(faces, 200u);
    EXPECT_LE(differ, faces / 50) << differ << " of " << faces << " mesh pixels in another face's colour";
}

}  // namespace
}  // namespace csgray
