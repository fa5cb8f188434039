// The disk cache of tessellated shapes (importers/freecad/brep_cache.h): a second load is served
// from it without a worker; the key follows the BRep's bytes and the tolerance; a damaged entry
// is a miss; --no-cache (an empty folder name) writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "brep_pool_support.h"
#include "importers/freecad/brep_pool.h"
#include "importers/freecad/fcstd_reader.h"

namespace csgray {
namespace {

using namespace test::brep;
namespace fs = std::filesystem;

std::vector<fs::path> entries(const std::string& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path());
    return out;
}

TEST(BrepCache, ASecondLoadIsServedFromTheDisk) {
    test::TempDir dir;
    const std::string fixture = test::source_path("tests/importers/freecad/fixtures/breps.FCStd");
    freecad::FcstdReadOptions o;
    o.mesh.cache_dir = dir.file("breps");
    freecad::BrepPoolStats first, second;
    Tree a, b;
    o.mesh.stats = &first;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture, a, nullptr, o).ok);
    o.mesh.stats = &second;
    ASSERT_TRUE(freecad::read_fcstd_file(fixture, b, nullptr, o).ok);
    ASSERT_GT(first.shapes, 0u);
    EXPECT_EQ(first.from_cache, 0u);
    EXPECT_EQ(first.stored, first.shapes);
    EXPECT_EQ(entries(o.mesh.cache_dir).size(), first.shapes);
    EXPECT_EQ(second.from_cache, second.shapes);
    EXPECT_EQ(second.forked, 0u);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        ASSERT_EQ(a.meshes[i].vertices.size(), b.meshes[i].vertices.size());
        ASSERT_EQ(a.meshes[i].triangles, b.meshes[i].triangles);
        for (size_t v = 0; v < a.meshes[i].vertices.size(); ++v) {
            EXPECT_EQ(a.meshes[i].vertices[v].x, b.meshes[i].vertices[v].x);
            EXPECT_EQ(a.meshes[i].vertices[v].z, b.meshes[i].vertices[v].z);
        }
    }
}

TEST(BrepCache, KeyedByTheShapesBytesAndTheTolerance) {
    const auto shapes = fixture_breps("breps.FCStd");
    ASSERT_FALSE(shapes.empty());
    test::TempDir dir;
    freecad::BrepMeshOptions o;
    o.cache_dir = dir.file("c");
    freecad::BrepPoolStats stats;
    o.stats = &stats;
    auto read = [&](const std::string& brep, double deviation) {
        freecad::BrepJob j;
        j.brep = brep;
        j.where = {"t.FCStd", 0, 0, "S"};
        j.tolerance.deviation = deviation;
        std::vector<freecad::BrepResult> r;
        freecad::read_breps({j}, o, freecad::brep_deadline(o), "t.FCStd", r);
        EXPECT_TRUE(r[0].status.ok) << r[0].status.to_string();
        return r[0];
    };
    const std::string brep = shapes[0].second;
    freecad::BrepResult coarse = read(brep, 2.0);
    EXPECT_FALSE(coarse.from_cache);
    EXPECT_TRUE(read(brep, 2.0).from_cache);
    freecad::BrepResult fine = read(brep, 0.1);  // another tolerance: another mesh
    EXPECT_FALSE(fine.from_cache);
    EXPECT_GT(fine.mesh.triangles.size(), coarse.mesh.triangles.size());
    EXPECT_FALSE(read(brep + "\n", 2.0).from_cache);  // other bytes, even the same shape
    EXPECT_EQ(stats.forked, 3u);
}

TEST(BrepCache, ADamagedEntryIsAMissAndIsWrittenAgain) {
    const auto shapes = fixture_breps("breps.FCStd");
    ASSERT_FALSE(shapes.empty());
    test::TempDir dir;
    freecad::BrepMeshOptions o;
    o.cache_dir = dir.file("c");
    std::vector<freecad::BrepJob> jobs(1);
    jobs[0].brep = shapes[0].second;
    jobs[0].where = {"t.FCStd", 0, 0, "S"};
    std::vector<freecad::BrepResult> r;
    freecad::read_breps(jobs, o, freecad::brep_deadline(o), "t.FCStd", r);
    ASSERT_TRUE(r[0].status.ok);
    const size_t triangles = r[0].mesh.triangles.size();
    auto files = entries(o.cache_dir);
    ASSERT_EQ(files.size(), 1u);
    // Cut the entry short, then garble a triangle's vertex index: both must be misses.
    for (int damage = 0; damage < 2; ++damage) {
        std::string bytes = test::read_file(files[0].string());
        if (damage == 0) bytes.resize(bytes.size() / 2);
        else for (size_t k = bytes.size() - 12; k < bytes.size(); ++k) bytes[k] = char(0xff);
        test::write_file(files[0].string(), bytes);
        freecad::BrepPoolStats stats;
        o.stats = &stats;
        freecad::read_breps(jobs, o, freecad::brep_deadline(o), "t.FCStd", r);
        ASSERT_TRUE(r[0].status.ok) << r[0].status.to_string();
        EXPECT_FALSE(r[0].from_cache);
        EXPECT_EQ(stats.forked, 1u);
        EXPECT_EQ(r[0].mesh.triangles.size(), triangles);
        EXPECT_EQ(stats.stored, 1u);
    }
}

TEST(BrepCache, NoCacheFlagLeavesTheCacheFolderAlone) {
    // Through the CLI: CSGRAY_CACHE_DIR is the root; the shapes go to its breps/ folder unless
    // --no-cache is given.
    test::TempDir dir;
    const std::string fixture = test::source_path("tests/importers/freecad/fixtures/breps.FCStd");
    const std::string run = "CSGRAY_CACHE_DIR=" + dir.file("root") + " " + test::csgray_binary() + " info " + fixture;
    ASSERT_EQ(test::run_command(run + " --no-cache >/dev/null 2>&1"), 0);
    EXPECT_FALSE(fs::exists(dir.file("root/breps")));
    ASSERT_EQ(test::run_command(run + " >/dev/null 2>&1"), 0);
    EXPECT_FALSE(entries(dir.file("root/breps")).empty());
}

}  // namespace
}  // namespace csgray
