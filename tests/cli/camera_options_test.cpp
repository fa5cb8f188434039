// OpenSCAD-compatible camera flags (cli/camera_options.h). The conventions are checked as
// properties (the vector form reproduces its eye, gimbal and vector forms describe the same
// view, viewall's distance), then against the real thing: openscad's own PNG export under
// xvfb-run and csgray's render with the same flags must show the same silhouette.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "cli/camera_options.h"
#include "compare/png_reader.h"
#include "silhouette_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using cli::OpenScadCameraArgs;

constexpr double kSinHalfFov = 0.19509032201612825;  // sin(22.5 / 2 degrees)

Box test_bounds() { return {{0, 0, 0}, {40, 20, 16}}; }

Camera camera_of(const OpenScadCameraArgs& args, Box bounds = test_bounds()) {
    Camera c;
    Status st = cli::openscad_camera(args, bounds, 300, 200, c);
    EXPECT_TRUE(st.ok) << st.to_string();
    return c;
}

void expect_near(Vec3 a, Vec3 b, double tol, const std::string& what) {
    EXPECT_NEAR(length(a - b), 0, tol) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
                                       << b.y << ", " << b.z << ")";
}

std::string numbers(std::initializer_list<double> v) {
    std::string s;
    char buf[40];
    for (double x : v) {
        std::snprintf(buf, sizeof buf, "%.17g", x);
        s += (s.empty() ? "" : ",") + std::string(buf);
    }
    return s;
}

TEST(CameraOptions, DefaultIsOpenScadsViewAllFromItsDefaultAngle) {
    OpenScadCameraArgs args;
    args.imgsize = "300,200";
    Camera c = camera_of(args);
    Box b = test_bounds();
    expect_near(c.target, b.center(), 1e-12, "target");
    EXPECT_NEAR(length(c.eye - c.target), b.diagonal() / 2 / kSinHalfFov, 1e-9);
    // $vpr = [55, 0, 25], the direction csgray's own fit_camera uses.
    Camera fit = fit_camera(b, 300, 200);
    expect_near(normalize(c.eye - c.target), normalize(fit.eye - fit.target), 1e-12, "view direction");
    EXPECT_EQ(c.fov_degrees, 22.5);
}

TEST(CameraOptions, VectorFormLooksFromItsEyeAtItsCenterWithoutRoll) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-100, 100);
    for (int i = 0; i < 200; ++i) {
        Vec3 eye{u(rng), u(rng), u(rng)}, center{u(rng), u(rng), u(rng)};
        OpenScadCameraArgs args;
        args.camera = numbers({eye.x, eye.y, eye.z, center.x, center.y, center.z});
        Camera c = camera_of(args);
        expect_near(c.eye, eye, 1e-9 * (1 + length(eye - center)), "eye");
        expect_near(c.target, center, 1e-12, "target");
        Vec3 f = normalize(center - eye);
        EXPECT_NEAR(dot(c.up, f), 0, 1e-12);
        // No roll: the image's right vector stays horizontal.
        EXPECT_NEAR(normalize(cross(f, c.up)).z, 0, 1e-9);
        EXPECT_GE(c.up.z, -1e-12);
    }
}

TEST(CameraOptions, GimbalAndVectorFormsDescribeTheSameView) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> rx(1, 179), rz(-180, 180), t(-50, 50), d(10, 300);
    for (int i = 0; i < 200; ++i) {
        OpenScadCameraArgs gimbal;
        Vec3 vpt{t(rng), t(rng), t(rng)};
        gimbal.camera = numbers({vpt.x, vpt.y, vpt.z, rx(rng), 0, rz(rng), d(rng)});
        Camera g = camera_of(gimbal);
        OpenScadCameraArgs vector;
        vector.camera = numbers({g.eye.x, g.eye.y, g.eye.z, vpt.x, vpt.y, vpt.z});
        Camera v = camera_of(vector);
        expect_near(v.eye, g.eye, 1e-8, gimbal.camera);
        expect_near(normalize(v.up), normalize(g.up), 1e-9, gimbal.camera);
    }
    // rot_x = 90 looks horizontally along +y (from -y), rot_x = 0 straight down.
    OpenScadCameraArgs front;
    front.camera = "0,0,0,90,0,0,50";
    expect_near(camera_of(front).eye, {0, -50, 0}, 1e-12, "front");
    OpenScadCameraArgs top;
    top.camera = "0,0,0,0,0,0,50";
    expect_near(camera_of(top).eye, {0, 0, 50}, 1e-12, "top");
    expect_near(camera_of(top).up, {0, 1, 0}, 1e-12, "top's up");
}

TEST(CameraOptions, ViewAllMovesOnlyTheDistanceUnlessAutocentered) {
    OpenScadCameraArgs args;
    args.camera = "5,0,0,55,0,25,10";
    args.viewall = true;
    Camera c = camera_of(args);
    Box b = test_bounds();
    expect_near(c.target, {5, 0, 0}, 1e-12, "target");
    EXPECT_NEAR(length(c.eye - c.target), (length(b.center() - Vec3{5, 0, 0}) + b.diagonal() / 2) / kSinHalfFov, 1e-9);
    args.autocenter = true;
    expect_near(camera_of(args).target, b.center(), 1e-12, "autocentered target");
    // As in 2021.01, --autocenter without --viewall changes nothing.
    OpenScadCameraArgs only_center;
    only_center.camera = args.camera;
    only_center.autocenter = true;
    expect_near(camera_of(only_center).eye, camera_of(OpenScadCameraArgs{args.camera}).eye, 0, "autocenter alone");
}

TEST(CameraOptions, MalformedValuesAreRejectedWithTheFlagNamed) {
    Camera c;
    for (const char* bad : {"1,2,3", "1,2,3,4,5,6,7,8", "a,0,0,0,0,0,10", "0,0,0,0,0,0,0", "1,1,1,1,1,1", "0,0,0,55,0,25,"}) {
        OpenScadCameraArgs args;
        args.camera = bad;
        Status st = cli::openscad_camera(args, test_bounds(), 10, 10, c);
        EXPECT_FALSE(st.ok) << bad;
        EXPECT_NE(st.to_string().find("camera"), std::string::npos) << st.to_string();
    }
    for (const char* bad : {"0,5", "5", "5,5,5", "2.5,4", "x,4"}) {
        OpenScadCameraArgs args;
        args.imgsize = bad;
        int w = 0, h = 0;
        Status st = cli::openscad_image_size(args, w, h);
        EXPECT_FALSE(st.ok) << bad;
        EXPECT_NE(st.to_string().find("--imgsize"), std::string::npos) << st.to_string();
    }
    OpenScadCameraArgs ortho;
    ortho.projection = "orthographic";  // not one of openscad's words (o, ortho, orthogonal)
    Status st = cli::openscad_camera(ortho, test_bounds(), 10, 10, c);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.to_string().find("--projection expects"), std::string::npos) << st.to_string();
    ortho.projection = "ortho";
    EXPECT_TRUE(cli::openscad_camera(ortho, test_bounds(), 10, 10, c).ok);
    EXPECT_EQ(c.projection, Projection::Orthographic);
    OpenScadCameraArgs perspective;
    perspective.projection = "p";
    EXPECT_TRUE(cli::openscad_camera(perspective, test_bounds(), 10, 10, c).ok);
}

// Slow-ish (about 1 s per view): each view runs openscad under xvfb-run and csgray, which asks
// openscad for the .csg.
TEST(CameraOptions, SilhouetteMatchesTheRealOpenScadsPngExport) {
    if (test::run_command("command -v openscad && command -v xvfb-run") != 0)
        GTEST_SKIP() << "needs openscad and xvfb-run (apt-get install openscad xvfb)";
    test::TempDir dir;
    std::ofstream(dir.file("m.scad")) << "difference() {\n"
                                         "  union() { cube([30, 20, 10]); translate([30, 10, 0]) cylinder(r = 10, h = 16, $fn = 24); }\n"
                                         "  translate([12, 10, -1]) cylinder(r = 5, h = 12, $fn = 20);\n"
                                         "}\n";
    // The default view (viewall, autocenter), a gimbal camera, a vector camera in portrait.
    const std::vector<std::string> views{"--imgsize=240,160", "--camera=15,10,5,60,0,30,120 --imgsize=200,150",
                                         "--camera=70,-60,50,15,10,5 --imgsize=150,200"};
    for (size_t k = 0; k < views.size(); ++k) {
        std::string o = dir.file("openscad" + std::to_string(k) + ".png"), c = dir.file("csgray" + std::to_string(k) + ".png");
        std::string out;
        ASSERT_EQ(test::run_command("cd " + dir.path() + " && xvfb-run -a openscad -o " + o + " " + views[k] + " m.scad", &out), 0)
            << out;
        // --fidelity faceted: the same polygons openscad draws.
        ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + dir.file("m.scad") + " --fidelity faceted " + views[k] +
                                        " -o " + c,
                                    &out),
                  0)
            << out;
        compare::RgbImage io, ic;
        ASSERT_TRUE(compare::read_png_rgb(o, io).ok);
        ASSERT_TRUE(compare::read_png_rgb(c, ic).ok);
        ASSERT_EQ(io.width, ic.width);
        ASSERT_EQ(io.height, ic.height);
        test::SilhouetteDiff ov = test::silhouette_diff(io, ic);
        EXPECT_GT(ov.area, size_t(io.width) * io.height / 20) << views[k];
        // OpenGL rasterization and ray-casting at pixel centers decide a pixel the outline
        // crosses differently; nowhere else may they differ.
        EXPECT_EQ(ov.away_from_outline, 0u) << views[k] << ": " << ov.differing << " pixels differ";
        EXPECT_LT(ov.differing, ov.area / 20) << views[k];
        if (k == 1) {
            // The check has teeth: the same view turned by 8 degrees (outlines move by a few pixels) fails it.
            std::string turned = dir.file("turned.png");
            ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + dir.file("m.scad") +
                                            " --fidelity faceted --camera=15,10,5,60,0,38,120 --imgsize=200,150 -o " + turned,
                                        &out),
                      0)
                << out;
            compare::RgbImage it;
            ASSERT_TRUE(compare::read_png_rgb(turned, it).ok);
            EXPECT_GT(test::silhouette_diff(io, it).away_from_outline, 20u);
        }
    }
}

}  // namespace
}  // namespace csgray
