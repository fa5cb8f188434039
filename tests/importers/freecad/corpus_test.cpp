// Real FreeCAD documents against FreeCAD itself, per pixel: every .FCStd the installed FreeCAD
// ships (read in place under /usr/share/freecad) and every fixture make_fixtures.py writes.
// freecadcmd runs once for all of them (freecad_shapes.py: what FreeCAD shows, by its rules,
// tessellated by FreeCAD at a chord of 1e-3 of the shown box's diagonal); the test, per document,
// then renders csgray's import and FreeCAD's triangles with the cpu tracer from two opposite
// views and compares: hit or miss at every pixel whose 3x3 neighbourhood FreeCAD's render hits
// or misses throughout (away from silhouettes), and depth where both hit throughout, within
// three FreeCAD chords plus the depth step to the neighbours (a surface seen at a grazing angle
// moves along the ray by its chord error over the cosine). A document without a solid must
// import empty and `csgray render` says the model is empty; one FreeCAD cannot open (the
// AddonManager's macro files named .FCStd) must be refused by csgray too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/camera.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "cpu_reference/embree_renderer.h"
#include "importers/freecad/fcstd_reader.h"
#include "importers/openscad/stl_reader.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

bool have_freecadcmd() { return test::run_command("command -v freecadcmd >/dev/null 2>&1") == 0; }

// The fixtures (with the documents xlinks.FCStd links, under lib/ and sub/), then FreeCAD's own
// documents, in a fixed order.
std::vector<std::string> corpus() {
    std::vector<std::string> fixtures, shipped;
    for (const auto& e : fs::recursive_directory_iterator(test::source_path("tests/importers/freecad/fixtures")))
        if (e.path().extension() == ".FCStd") fixtures.push_back(e.path().string());
    std::error_code ec;
    if (fs::is_directory("/usr/share/freecad", ec))
        for (auto it = fs::recursive_directory_iterator("/usr/share/freecad", ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec))
            if (it->path().extension() == ".FCStd") shipped.push_back(it->path().string());
    std::sort(fixtures.begin(), fixtures.end());
    std::sort(shipped.begin(), shipped.end());
    fixtures.insert(fixtures.end(), shipped.begin(), shipped.end());
    return fixtures;
}

// FreeCAD's solids as one tree: a mesh leaf per solid under a union.
Tree mesh_tree(const nlohmann::json& stl_files, Box& bounds) {
    Tree tree;
    std::vector<uint32_t> leaves;
    for (const auto& f : stl_files) {
        TriangleMesh m;
        Status st = openscad::read_stl_file(f.get<std::string>(), m);
        EXPECT_TRUE(st.ok) << st.to_string();
        if (!st.ok || m.triangles.empty()) continue;
        for (const Vec3& v : m.vertices) bounds.expand(v);
        Primitive p;
        p.kind = PrimitiveKind::Mesh;
        p.shape = uint32_t(tree.meshes.size());
        tree.meshes.push_back(std::move(m));
        p.input_index = uint32_t(leaves.size());
        leaves.push_back(tree.add_leaf(p));
    }
    if (leaves.size() == 1) tree.root = leaves[0];
    else if (leaves.size() > 1) tree.root = tree.add_operation(NodeKind::Union, leaves);
    return tree;
}

Frame render(const FlatScene& scene, const Camera& camera, int w, int h) {
    EmbreeRenderer renderer(scene);
    TraceStats stats;
    Frame frame;
    Status st = render_frame(renderer, scene, camera, w, h, stats, frame);
    EXPECT_TRUE(st.ok) << st.to_string();
    return frame;
}

struct Agreement {
    size_t compared = 0, compared_hits = 0, hit_mismatch = 0, depth_compared = 0, depth_mismatch = 0;
    double worst_depth = 0;  // |difference| - tolerance, the worst pixel
    std::string first;       // the first hit/miss disagreement, for the message
};

void compare(const Frame& ours, const Frame& theirs, double chord, Agreement& a) {
    const int w = theirs.width, h = theirs.height;
    auto hit = [](const Frame& f, int x, int y) { return std::isfinite(f.depth[size_t(y) * f.width + x]); };
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const bool center = hit(theirs, x, y);
            bool uniform = true, ours_uniform = true;
            double step = 0;
            const double d = theirs.depth[size_t(y) * w + x];
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    uniform &= hit(theirs, x + dx, y + dy) == center;
                    ours_uniform &= hit(ours, x + dx, y + dy) == center;
                    if (center && hit(theirs, x + dx, y + dy))
                        step = std::max(step, std::fabs(theirs.depth[size_t(y + dy) * w + x + dx] - d));
                }
            if (!uniform) continue;
            ++a.compared;
            a.compared_hits += center;
            if (hit(ours, x, y) != center) {
                if (!a.hit_mismatch)
                    a.first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): FreeCAD's solid " +
                              std::to_string(theirs.id[size_t(y) * w + x]) + ", csgray's leaf " +
                              std::to_string(ours.id[size_t(y) * w + x]);
                ++a.hit_mismatch;
                continue;
            }
            if (!center || !ours_uniform) continue;
            ++a.depth_compared;
            const double diff = std::fabs(ours.depth[size_t(y) * w + x] - d), tolerance = 3 * chord + step;
            if (diff > tolerance) ++a.depth_mismatch;
            a.worst_depth = std::max(a.worst_depth, diff - tolerance);
        }
}

// One document against FreeCAD's entry for it; failures name the document (SCOPED_TRACE).
void check_document(const std::string& path, const nlohmann::json& ref) {
    Tree ours;
    Diagnostics notes;
    Status st = freecad::read_fcstd_file(path, ours, &notes);
    if (ref.contains("exception")) {  // FreeCAD cannot open it: neither may csgray
        EXPECT_FALSE(st.ok) << "FreeCAD says " << ref["exception"];
        std::printf("corpus %s: refused by both: %s\n", path.c_str(), st.to_string().c_str());
        return;
    }
    ASSERT_TRUE(st.ok) << st.to_string();
    for (const Diagnostic& n : notes) std::printf("corpus %s: %s\n", path.c_str(), n.to_string().c_str());
    FlatScene scene = flatten(ours);
    if (ref["stl"].empty()) {
        EXPECT_TRUE(scene.empty()) << "FreeCAD shows no solid";
        test::TempDir dir;
        std::string out;
        test::run_command(test::csgray_binary() + " render " + path + " -o " + dir.file("x.png") + " --size 16x12 2>&1", &out);
        EXPECT_NE(out.find("the model is empty"), std::string::npos) << out;
        std::printf("corpus %s: no solid in FreeCAD or csgray\n", path.c_str());
        return;
    }
    Box bounds;
    Tree theirs_tree = mesh_tree(ref["stl"], bounds);
    FlatScene theirs = flatten(theirs_tree);
    ASSERT_FALSE(scene.empty()) << "FreeCAD shows " << ref["shown"];
    const double chord = ref["tolerance"].get<double>();
    // Sparse assemblies (small parts far apart) get finer frames, so each part covers pixels
    // whose whole neighbourhood is on it.
    Agreement a;
    for (int w = 200, h = 150; w <= 800; w *= 2, h *= 2) {
        a = {};
        for (int view = 0; view < 2; ++view) {
            Camera camera = fit_camera(bounds, w, h);
            if (view == 1) camera.eye = camera.target * 2.0 - camera.eye;  // from the opposite side
            compare(render(scene, camera, w, h), render(theirs, camera, w, h), chord, a);
        }
        if (a.compared_hits >= 2000) break;
    }
    std::printf("corpus %s: %zu solid(s) shown (%s); %zu pixels compared (%zu hit), %zu differ in hit; depth at %zu, "
                "%zu beyond tolerance\n",
                path.c_str(), ref["stl"].size(), ref["shown"].dump().c_str(), a.compared, a.compared_hits, a.hit_mismatch,
                a.depth_compared, a.depth_mismatch);
    EXPECT_GT(a.compared_hits, 50u) << "the views should see the model";
    if (fs::path(path).filename() == "stale.FCStd") {
        // Deliberate: FreeCAD shows the stale stored box until a recompute; csgray builds the
        // parameters, as the recompute would (docs/freecad_importer.md).
        EXPECT_GT(a.hit_mismatch, 0u) << "the stale box should differ from FreeCAD's stored one";
        return;
    }
    EXPECT_GT(a.depth_compared, a.compared_hits / 2) << "both should hit where FreeCAD hits throughout";
    EXPECT_EQ(a.hit_mismatch, 0u) << "of " << a.compared << " pixels away from silhouettes; first at " << a.first;
    EXPECT_EQ(a.depth_mismatch, 0u) << "of " << a.depth_compared << "; worst by " << a.worst_depth << " (chord " << chord << ")";
}

// One test for the whole corpus: ctest runs each TEST in its own process, and freecadcmd's
// start and the export of every document (about 20 s) should happen once. Each document then
// takes well under a second.
TEST(FreecadCorpus, EveryDocumentRendersAsFreeCADShowsIt) {
    if (!have_freecadcmd()) GTEST_SKIP() << "freecadcmd not installed (Debian: freecad-python3)";
    const std::vector<std::string> documents = corpus();
    ASSERT_GT(documents.size(), 15u) << "the fixtures alone are 16 documents";
    test::TempDir dir;
    std::string list;
    for (const std::string& f : documents) list += (list.empty() ? "" : ":") + f;
    ASSERT_EQ(test::run_command("mkdir -p " + dir.file("home") + " " + dir.file("out")), 0);
    std::string log;
    test::run_command("HOME=" + dir.file("home") + " CSGRAY_FCSTD='" + list + "' CSGRAY_OUT=" + dir.file("out") +
                          " timeout 300 freecadcmd " + test::source_path("tests/importers/freecad/freecad_shapes.py") + " 2>&1",
                      &log);
    std::ifstream in(dir.file("out/index.json"));
    ASSERT_TRUE(in) << "freecadcmd wrote no index.json:\n" << log.substr(log.size() > 3000 ? log.size() - 3000 : 0);
    std::map<std::string, nlohmann::json> by_file;
    for (const auto& entry : nlohmann::json::parse(in)) by_file[entry["file"].get<std::string>()] = entry;
    for (const std::string& path : documents) {
        SCOPED_TRACE(path);
        ASSERT_TRUE(by_file.count(path)) << "not in freecad_shapes.py's index";
        check_document(path, by_file.at(path));
    }
}

}  // namespace
}  // namespace csgray
