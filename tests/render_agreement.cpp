#include "render_agreement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/model.h"
#include "core/camera.h"
#include "core/frame_io.h"
#include "oracle/oracle.h"
#include "test_helpers.h"

namespace csgray::test {

void compare_cpu_and_oracle(const std::string& model, const RenderAgreementOptions& options, RenderAgreement& out) {
    TempDir dir;
    for (const std::string r : {"cpu", "oracle"}) {
        std::string command = csgray_binary() + " render " + model + " --size " + options.size + " --renderer " + r +
                              (r == "oracle" ? " --no-optimize" : "") + " --depth " + dir.file(r + "_d.pfm") +
                              " --ids " + dir.file(r + "_i.pfm");
        if (options.normals) command += " --normals " + dir.file(r + "_n.pfm");
        if (options.png) command += " -o " + dir.file(r + ".png");
        std::string log;
        int rc = run_command(command, &log);
        ASSERT_EQ(rc, 0) << r << ": " << log;
    }
    PfmImage cd, od, ci, oi, cn, on;
    if (options.normals) {
        ASSERT_TRUE(read_pfm(dir.file("cpu_n.pfm"), cn).ok);
        ASSERT_TRUE(read_pfm(dir.file("oracle_n.pfm"), on).ok);
    }
    ASSERT_TRUE(read_pfm(dir.file("cpu_d.pfm"), cd).ok);
    ASSERT_TRUE(read_pfm(dir.file("oracle_d.pfm"), od).ok);
    ASSERT_TRUE(read_pfm(dir.file("cpu_i.pfm"), ci).ok);
    ASSERT_TRUE(read_pfm(dir.file("oracle_i.pfm"), oi).ok);
    pipeline::Model loaded;
    pipeline::LoadOptions unoptimized;
    unoptimized.optimize = false;
    ASSERT_TRUE(pipeline::load(model, unoptimized, loaded).ok);
    Camera cam = fit_camera(loaded.scene.bounds, cd.width, cd.height);
    out = RenderAgreement{};
    out.pixels = cd.data.size();
    for (size_t i = 0; i < cd.data.size(); ++i) {
        bool ch = std::isfinite(cd.data[i]), oh = std::isfinite(od.data[i]);
        out.hits += oh;
        // PFM stores float: 1e-5 relative is a few float ulps of depth.
        if (ch != oh || (ch && std::fabs(cd.data[i] - od.data[i]) > 1e-5f * std::fabs(od.data[i]))) ++out.depth_mismatch;
        // A wrong FlipR shows in neither depth nor id (shading uses |cos|): only in the normal.
        if (options.normals && ch && oh) {
            double d = 0;
            for (int c = 0; c < 3; ++c) d += double(cn.data[3 * i + c]) * double(on.data[3 * i + c]);
            out.normal_mismatch += d < 0.999 && ci.data[i] == oi.data[i];
        }
        if (ci.data[i] == oi.data[i]) continue;
        Ray ray = cam.primary_ray(int(i % cd.width), int(i / cd.width), cd.width, cd.height);
        bool shared_face = false;
        for (const Crossing& c : oracle_crossings(loaded.scene, ray))
            shared_face |= loaded.scene.primitives[c.primitive].info.y == uint32_t(ci.data[i]) &&
                           std::fabs(c.t - od.data[i]) <= 1e-5 * od.data[i];
        (shared_face ? out.coincident : out.id_mismatch)++;
    }
}

}  // namespace csgray::test
