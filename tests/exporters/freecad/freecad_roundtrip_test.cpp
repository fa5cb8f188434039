// `.csg -> .FCStd` accepted by the real FreeCAD: random trees written as .csg, converted by the
// csgray binary, opened and recomputed by freecadcmd 0.20 (one run for all files; its start-up is
// most of the cost). Every object must recompute without error into a valid shape, and the top
// shape's volume (measured on FreeCAD's own fine tessellation, see freecad_check.py for why not
// Shape.Volume) must match CGAL's volume of the original tree within 0.5% (the judge:
// ground_truth::evaluate, exact booleans on a smooth tessellation). CGAL's tessellation is made
// twenty times finer than its default, a chord error of 5e-5 of the diagonal, because its
// inscribed facets lose volume, most on thin tori: on seeds 11/12 the deficit against the limit
// is 0.8% at the default 1e-3, 0.16% at 2e-4 and 0.04% at 5e-5 (measured), and anything near the
// 0.5% tolerance would make the judge, not the converter, decide the test. The oracle's
// ray-integrated volume of the exact quadrics (oracle/volume.h, converged to ~2e-4) must agree
// with CGAL's within 0.1%, so a fault in either judge shows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/flatten.h"
#include "exporters/openscad/csg_writer.h"
#include "ground_truth/ground_truth.h"
#include "importers/native/csgb.h"
#include "importers/openscad/csg_reader.h"
#include "oracle/volume.h"
#include "test_helpers.h"

namespace csgray {
namespace {

bool have_freecadcmd() { return test::run_command("command -v freecadcmd") == 0; }

// Runs tests/exporters/freecad/freecad_check.py on the files; HOME is a temporary folder so FreeCAD's
// user settings neither leak in nor get written to the real home.
nlohmann::json freecad_check(const test::TempDir& dir, const std::vector<std::string>& files) {
    std::string list;
    for (const std::string& f : files) list += (list.empty() ? "" : ":") + f;
    const std::string result = dir.file("freecad_result.json");
    std::filesystem::create_directories(dir.file("home"));
    std::string out;
    test::run_command("cd " + dir.path() + " && HOME=" + dir.file("home") + " CSGRAY_FCSTD='" + list + "' CSGRAY_RESULT=" + result +
                          " freecadcmd " + test::source_path("tests/exporters/freecad/freecad_check.py"),
                      &out);
    std::ifstream in(result);
    if (!in) {
        ADD_FAILURE() << "freecadcmd wrote no result:\n" << out.substr(out.size() > 4000 ? out.size() - 4000 : 0);
        return nlohmann::json::array();
    }
    return nlohmann::json::parse(in);
}

// The file the converter reads: the .csg, unless csgray's .csg reader cannot read it back (a
// torus is written as rotate_extrude, which that reader may not know yet); then the native .csgb
// of the same tree.
std::string source_file(const Tree& tree, const std::string& base) {
    EXPECT_TRUE(exporters::write_csg_file(base + ".csg", tree).ok);
    Tree back;
    if (openscad::read_csg_file(base + ".csg", back, nullptr).ok) return base + ".csg";
    EXPECT_TRUE(native::write_csgb_file(base + ".csgb", tree).ok);
    return base + ".csgb";
}

TEST(FreecadRoundTrip, RandomTreesRecomputeIntoValidShapesOfTheSameVolume) {
    if (!have_freecadcmd()) GTEST_SKIP() << "freecadcmd is not installed (Debian: freecad-python3)";
    test::TempDir dir;
    // Slow-ish (~10 s on 2 cores) because FreeCAD is: small trees (2-7 leaves), each a handful
    // of booleans on B-spline faces plus a tessellation; the seeds span every leaf form
    // (parametric primitives, ellipsoids, sheared cones and tori, polyhedra, meshes).
    const std::vector<uint64_t> seeds{11, 12, 13, 14};
    std::vector<std::string> fcstd;
    std::vector<double> volumes, oracle_volumes;
    for (uint64_t seed : seeds) {
        Tree tree = test::random_tree(seed, {2, 7, 0.2, 1.0});
        const std::string base = dir.file("t" + std::to_string(seed));
        std::string out;
        ASSERT_EQ(test::run_command(test::csgray_binary() + " convert " + source_file(tree, base) + " " + base + ".FCStd", &out), 0) << out;
        fcstd.push_back(base + ".FCStd");
        ground_truth::EvaluateOptions cgal;
        cgal.chord_fraction = 5e-5;
        cgal.cache_dir = dir.file("cgal_cache");
        ground_truth::EvaluatedMesh exact;
        ASSERT_TRUE(ground_truth::evaluate(tree, cgal, exact).ok);
        volumes.push_back(exact.volume);
        // 200 cells across: converged to ~2e-4 relative for these solids (checked against 1600).
        const double oracle = oracle_volume(flatten(tree), {200});
        oracle_volumes.push_back(oracle);
        EXPECT_NEAR(exact.volume, oracle, 1e-3 * oracle + 1e-9) << "CGAL and the oracle disagree, seed " << seed;
    }
    nlohmann::json results = freecad_check(dir, fcstd);
    ASSERT_EQ(results.size(), seeds.size());
    int nonempty = 0;
    for (size_t i = 0; i < seeds.size(); ++i) {
        const nlohmann::json& r = results[i];
        SCOPED_TRACE("seed " + std::to_string(seeds[i]) + ": " + r.dump());
        ASSERT_FALSE(r.contains("exception"));
        EXPECT_TRUE(r["errors"].empty());
        EXPECT_TRUE(r["invalid"].empty());
        EXPECT_EQ(r["tops"].size(), 1u);
        const double v = r["volume"].get<double>();
        // OCCT's own integral, only loosely: it is the one a FreeCAD user sees.
        EXPECT_NEAR(r["gprop_volume"].get<double>(), volumes[i], 0.02 * volumes[i] + 1e-9);
        EXPECT_NEAR(v, volumes[i], 0.005 * volumes[i] + 1e-9) << "CGAL's volume " << volumes[i];
        nonempty += volumes[i] > 1e-3;
        if (volumes[i] > 0)
            std::printf("seed %llu: CGAL volume %.6g; FreeCAD's %+.3f%%, the oracle's %+.3f%% from it\n",
                        (unsigned long long)seeds[i], volumes[i], 100 * (v / volumes[i] - 1),
                        100 * (oracle_volumes[i] / volumes[i] - 1));
    }
    EXPECT_GE(nonempty, 3) << "the seeds should give solids, not empty intersections";
}

}  // namespace
}  // namespace csgray
