// The viewer's reload trigger (gpu_renderer/viewer/file_watch.h): a change is reported once, and
// only after the file has stopped changing, so a model still being written is never loaded.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "gpu_renderer/viewer/file_watch.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using std::chrono::milliseconds;

void append(const std::string& path, const std::string& bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::app);
    f << bytes;
}

TEST(FileWatch, ReportsAChangeOnlyOnceTheFileHoldsStill) {
    test::TempDir dir;
    const std::string path = dir.file("m.csg");
    test::write_file(path, "cube(1);\n");
    viewer::FileWatch watch(path);
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(0)));  // nothing new
    // A writer still at work: every poll sees a different size, so none reports a change.
    for (int i = 0; i < 5; ++i) {
        append(path, "sphere(" + std::to_string(i) + ");\n");
        EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(0))) << "reported while still being written, write " << i;
    }
    // Done writing: the same stamp on the next poll is the settled change, reported once.
    EXPECT_TRUE(watch.changed(milliseconds(0), milliseconds(0)));
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(0)));
}

TEST(FileWatch, ASettledChangeWaitsOutTheSettleInterval) {
    test::TempDir dir;
    const std::string path = dir.file("m.csg");
    test::write_file(path, "cube(1);\n");
    viewer::FileWatch watch(path);
    append(path, "sphere(1);\n");
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(60000)));
    // Unchanged, but not yet for a minute: still not reported.
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(60000)));
    EXPECT_TRUE(watch.changed(milliseconds(0), milliseconds(0)));
}

TEST(FileWatch, AFileMissingForAMomentIsNoChange) {
    test::TempDir dir;
    const std::string path = dir.file("m.csg");
    test::write_file(path, "cube(1);\n");
    viewer::FileWatch watch(path);
    std::remove(path.c_str());
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(0)));
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(0)));
    test::write_file(path, "cube(2);\n");  // same size as before; the mtime differs (or is the same tick)
    watch.changed(milliseconds(0), milliseconds(0));
    append(path, "sphere(1);\n");
    EXPECT_FALSE(watch.changed(milliseconds(0), milliseconds(0)));
    EXPECT_TRUE(watch.changed(milliseconds(0), milliseconds(0)));
}

}  // namespace
}  // namespace csgray
