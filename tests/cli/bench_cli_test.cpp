// `csgray bench` over the backend registry: every backend times real frames of the model, not
// blank ones (the mesh backend once timed an emptied tree).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "test_helpers.h"

namespace csgray {
namespace {

double json_number(const std::string& json, const std::string& key) {
    std::smatch m;
    if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return -1;
    return std::stod(m[1]);
}

TEST(BenchCli, EveryCsgBackendTimesFramesOfTheModel) {
    test::TempDir dir;
    // A cube with a hole through it: half the view's pixels or so are the model.
    test::write_file(dir.file("m.csg"), "difference() { cube(size = [2, 2, 2], center = true); "
                                        "cylinder(h = 4, r1 = 0.5, r2 = 0.5, center = true); }\n");
    double cpu_hits = -1;
    for (const char* renderer : {"cpu", "oracle", "mesh"}) {
        std::string out;
        ASSERT_EQ(test::run_command(test::csgray_binary() + " bench " + dir.file("m.csg") + " --renderer " + renderer +
                                        " --size 32x24 --frames 2 --warmup 0 --json 2>/dev/null",
                                    &out),
                  0)
            << renderer << ": " << out;
        const double hits = json_number(out, "hit_fraction");
        EXPECT_GT(hits, 0.1) << renderer << ": " << out;
        if (cpu_hits < 0) cpu_hits = hits;
        // The same camera and model: the fraction of pixels covered agrees to a few edge pixels.
        EXPECT_NEAR(hits, cpu_hits, 0.05) << renderer << ": " << out;
    }
}

}  // namespace
}  // namespace csgray
