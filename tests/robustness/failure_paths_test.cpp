// What csgray does when its surroundings fail, as a user sees it from the real binary: no GL
// context, openscad missing or failing, an input that changes while it is read, a scene too big
// for memory, non-finite or singular matrices, degenerate sizes. Each is a message and a non-zero
// exit with no output file, except where OpenSCAD itself renders an (empty) model.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <unistd.h>

#include "core/frame_io.h"
#include "importers/native/csgb.h"
#include "../gpu_renderer/gpu_test_support.h"
#include "robustness_support.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;
using test::expect_clean_failure;
using test::write_file;

TEST(FailurePath, NoGlContextNamesTheCpuRendererAndWritesNothing) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), "cube(1);\n");
    // glvnd's libEGL loads the vendor (NVIDIA or Mesa) its JSON files name; pointing it at none
    // leaves no EGL implementation at all, as on a machine without GL drivers.
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --renderer gpu --size 8x8 -o " + dir.file("o.png") + " --ids " + dir.file("i.pfm"),
                         {"m.csg"}, {"no OpenGL 4.3 context could be created", "--renderer cpu"},
                         "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json");
    expect_clean_failure(dir, "bench " + dir.file("m.csg") + " --renderer gpu --size 8x8 --frames 1", {"m.csg"},
                         {"no OpenGL 4.3 context could be created"}, "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json");
}

TEST(FailurePath, MissingOpenscadSaysHowToGetIt) {
    test::TempDir dir;
    write_file(dir.file("m.scad"), "cube(1);\n");
    expect_clean_failure(dir, "render " + dir.file("m.scad") + " --openscad /nonexistent/openscad -o " + dir.file("o.png"), {"m.scad"},
                         {dir.file("m.scad"), "cannot run '/nonexistent/openscad'", "--openscad PATH"});
    // Not on PATH: an empty folder as the whole PATH (csgray itself is named by its full path).
    fs::create_directory(dir.file("empty-bin"));
    expect_clean_failure(dir, "render " + dir.file("m.scad") + " -o " + dir.file("o.png"), {"m.scad", "empty-bin"},
                         {"cannot run 'openscad'", "apt-get install openscad"}, "PATH=" + dir.file("empty-bin"));
}

TEST(FailurePath, FailingOpenscadIsRelayed) {
    test::TempDir dir;
    write_file(dir.file("bad.scad"), "cube(1;\n");
    // The real openscad refusing the file: its error, located in the .scad.
    expect_clean_failure(dir, "render " + dir.file("bad.scad") + " -o " + dir.file("o.png"), {"bad.scad"},
                         {dir.file("bad.scad") + ":", "syntax error"});
    // A program that exits 1 and writes nothing: reported, not mistaken for an empty model.
    write_file(dir.file("m.scad"), "cube(1);\n");
    expect_clean_failure(dir, "render " + dir.file("m.scad") + " --openscad /bin/false -o " + dir.file("o.png"), {"bad.scad", "m.scad"},
                         {dir.file("m.scad")});
}

// `convert --verify` runs freecadcmd (the one csgray command that does): missing, failing,
// hanging, or reporting a broken document, and the output never appears.
TEST(FailurePath, MissingFreecadcmdSaysHowToGetIt) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), "cube(1);\n");
    expect_clean_failure(dir, "convert " + dir.file("m.csg") + " " + dir.file("o.FCStd") + " --verify --freecadcmd /nonexistent/freecadcmd",
                         {"m.csg"}, {dir.file("o.FCStd"), "cannot run '/nonexistent/freecadcmd'", "apt-get install freecad-python3", "--freecadcmd PATH"});
    fs::create_directory(dir.file("empty-bin"));
    expect_clean_failure(dir, "convert " + dir.file("m.csg") + " " + dir.file("o.FCStd") + " --verify", {"m.csg", "empty-bin"},
                         {"cannot run 'freecadcmd'", "apt-get install freecad-python3"}, "PATH=" + dir.file("empty-bin"));
}

TEST(FailurePath, FailingFreecadcmdKeepsTheOutputFromAppearing) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), "difference() { cube(2); sphere(1); }\n");
    const std::string convert = "convert " + dir.file("m.csg") + " " + dir.file("o.FCStd") + " --verify --freecadcmd ";
    // Exits with an error and writes no report.
    expect_clean_failure(dir, convert + "/bin/false", {"m.csg"}, {dir.file("o.FCStd"), "/bin/false exited with status 1"});
    // Stand-ins for FreeCAD that do report, as freecadcmd runs the check script: a document it
    // cannot open, objects left in error, a shape that is not valid.
    auto fake = [&](const std::string& name, const std::string& report) {
        write_file(dir.file(name), "#!/bin/sh\nprintf '%s' '" + report + "' > \"$CSGRAY_RESULT\"\n");
        fs::permissions(dir.file(name), fs::perms::owner_all);
        return dir.file(name);
    };
    const std::set<std::string> inputs{"m.csg", "open.sh", "error.sh", "invalid.sh", "hang.sh"};
    const std::string open = fake("open.sh", R"j({"exception": "OSError: File does not exist"})j");
    const std::string error = fake("error.sh", R"j({"objects": 3, "errors": ["Cut (m.csg:1:1)"], "invalid": []})j");
    const std::string invalid = fake("invalid.sh", R"j({"objects": 3, "errors": [], "invalid": ["Sphere (m.csg:1:27)"]})j");
    write_file(dir.file("hang.sh"), "#!/bin/sh\nsleep 30\n");
    fs::permissions(dir.file("hang.sh"), fs::perms::owner_all);
    expect_clean_failure(dir, convert + open, inputs, {"FreeCAD could not open and recompute it", "File does not exist"});
    expect_clean_failure(dir, convert + error, inputs, {"left 1 object(s) in error: Cut (m.csg:1:1)"});
    expect_clean_failure(dir, convert + invalid, inputs, {"1 shape(s) null or not valid: Sphere (m.csg:1:27)"});
    expect_clean_failure(dir, convert + dir.file("hang.sh") + " --verify-timeout 1", inputs, {"did not finish checking within 1 s"});
    // With --force over an existing file: the old file stays as it was.
    write_file(dir.file("o.FCStd"), "old");
    std::set<std::string> with_old = inputs;
    with_old.insert("o.FCStd");
    expect_clean_failure(dir, convert + invalid + " --force", with_old, {"not valid"});
    EXPECT_EQ(test::read_file(dir.file("o.FCStd")), "old");
}

TEST(FailurePath, AFileThatNeverEndsStopsAtTheSizeLimit) {
    test::TempDir dir;
    // /dev/zero, a file that never ends: every reader takes only regular files (core/input_file.h),
    // so it is refused before a byte is read. A regular file past the limit is stopped by it.
    fs::create_symlink("/dev/zero", dir.file("zero.csg"));
    fs::create_symlink("/dev/zero", dir.file("zero.csgb"));
    write_file(dir.file("big.csg"), "group() {\n" + std::string(1000001, ' ') + "}\n");
    const std::set<std::string> inputs{"zero.csg", "zero.csgb", "big.csg"};
    expect_clean_failure(dir, "render " + dir.file("big.csg") + " --max-file-bytes 1000000 -o " + dir.file("o.png"), inputs,
                         {dir.file("big.csg"), "exceed the limit of 1000000", "--max-file-bytes"});
    for (const char* name : {"zero.csg", "zero.csgb"})
        expect_clean_failure(dir, "render " + dir.file(name) + " -o " + dir.file("o.png"), inputs,
                             {dir.file(name), "a character device, not a regular file"});
}

// A scene written in place (truncated, then rewritten: what `cp` or a plain editor save does)
// while it is read, as the viewer's reload reads it. Each read must succeed or fail with a
// Status; before the native reader copied files instead of mapping them, the truncation raised
// SIGBUS inside the decoder and killed the process.
TEST(FailurePath, ASceneRewrittenWhileReadIsAnErrorNotACrash) {
    Tree t;
    std::vector<uint32_t> leaves;
    for (int i = 0; i < 100000; ++i) {
        Primitive p;
        p.transform = Affine::translation({2.0 * i, 0, 0});
        p.input_index = uint32_t(i);
        leaves.push_back(t.add_leaf(p));
    }
    t.root = t.add_operation(NodeKind::Union, leaves);
    std::string bytes;
    ASSERT_TRUE(native::encode_csgb(t, "big.csgb", bytes).ok);
    test::TempDir dir;
    const std::string path = dir.file("big.csgb");
    write_file(path, bytes);
    std::atomic<bool> stop{false};
    std::thread writer([&] {
        while (!stop) {
            FILE* f = std::fopen(path.c_str(), "r+b");
            if (!f) continue;
            if (::ftruncate(fileno(f), 0) == 0) std::fwrite(bytes.data(), 1, bytes.size(), f);
            std::fclose(f);
        }
    });
    int ok = 0, failed = 0;
    for (int i = 0; i < 40; ++i) {
        Tree back;
        Status st = native::read_csgb_file(path, back);
        if (st.ok) {
            ++ok;
            EXPECT_EQ(back.primitives.size(), t.primitives.size());
        } else {
            ++failed;
            EXPECT_NE(st.to_string().find(path), std::string::npos) << st.to_string();
        }
    }
    stop = true;
    writer.join();
    EXPECT_EQ(ok + failed, 40);
}

TEST(FailurePath, AHugeSceneIsRefusedBeforeItIsAllocated) {
    test::TempDir dir;
    // 34 bytes for 2 * 10^6 * 5 * 10^5 = 10^12 triangles: the default triangle limit refuses it
    // at once (no gigabytes allocated first; the test would take minutes and then be killed).
    write_file(dir.file("s.csg"), "sphere($fn = 1000000, r = 1);\n");
    expect_clean_failure(dir, "render " + dir.file("s.csg") + " --fidelity faceted -o " + dir.file("o.png"), {"s.csg"},
                         {dir.file("s.csg") + ":1:1", "triangles exceed the limit", "--max-triangles"});
    // A lowered node limit stands for a scene too big for this machine's memory.
    std::string many = "union() {\n";
    for (int i = 0; i < 3000; ++i) many += "  translate([" + std::to_string(i) + ", 0, 0]) cube(1);\n";
    write_file(dir.file("many.scad"), many + "}\n");
    expect_clean_failure(dir, "render " + dir.file("many.scad") + " --max-nodes 1000 -o " + dir.file("o.png"), {"s.csg", "many.scad"},
                         {"exceed the limit of 1000", "--max-nodes"});
}

TEST(FailurePath, NonFiniteMatricesAreErrorsWithTheirLocation) {
    test::TempDir dir;
    write_file(dir.file("nan.csg"), "union() {\n  multmatrix([[1, 0, 0, 0], [0, nan, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(1);\n}\n");
    write_file(dir.file("inf.csg"), "multmatrix([[1, 0, 0, 1e999], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(1);\n");
    const std::set<std::string> inputs{"nan.csg", "inf.csg", "inf.json"};
    write_file(dir.file("inf.json"), R"({"format": "csgray-scene", "version": 1, "root": 0, "nodes": [{"leaf": 0}],
  "primitives": [{"kind": "box", "transform": [[1, 0, 0, 0], [0, 1e999, 0, 0], [0, 0, 1, 0]]}]})");
    expect_clean_failure(dir, "render " + dir.file("nan.csg") + " -o " + dir.file("o.png"), inputs,
                         {dir.file("nan.csg") + ":2:", "not finite"});
    expect_clean_failure(dir, "render " + dir.file("inf.csg") + " -o " + dir.file("o.png"), inputs,
                         {dir.file("inf.csg") + ":1:", "not finite"});
    expect_clean_failure(dir, "convert " + dir.file("inf.json") + " " + dir.file("o.csgb"), inputs, {dir.file("inf.json") + ":2:", "number overflow"});
}

// All pixels of an --ids image are misses.
bool all_background(const std::string& ids_path) {
    PfmImage ids;
    if (!read_pfm(ids_path, ids).ok) return false;
    for (float v : ids.data)
        if (v != -1.0f) return false;
    return !ids.data.empty();
}

// OpenSCAD 2021.01 itself (checked with `openscad -o x.png` under xvfb and `-o x.stl`):
// cube(0), cube(-1), cube([1,0,1]), sphere(0), sphere(-1) and cylinder(h=0) are empty, not
// errors; the PNG export exits 0 with an empty scene, the STL export says "Current top level
// object is empty." and writes nothing; in a union() the other children remain. csgray's render
// follows the PNG export: exit 0, a warning naming the statement, an image without the solid.
TEST(FailurePath, DegenerateSizesAreEmptyAsInOpenscad) {
    test::TempDir dir;
    const char* degenerate[] = {"cube(0);", "cube(-1);", "cube([1, 0, 1]);", "sphere(0);", "sphere(-1);",
                                "cylinder(h = 0, r = 1);", "cylinder(h = 1, r1 = 0, r2 = 0);"};
    for (const char* stmt : degenerate) {
        write_file(dir.file("d.csg"), std::string(stmt) + "\n");
        std::string out;
        // --force: each statement renders over the last one's image (docs/robustness.md, "Outputs").
        int rc = test::run_command(test::csgray_binary() + " render " + dir.file("d.csg") + " --size 16x16 --force -o " + dir.file("o.png") +
                                       " --ids " + dir.file("i.pfm"), &out);
        EXPECT_EQ(rc, 0) << stmt << "\n" << out;
        EXPECT_NE(out.find(dir.file("d.csg") + ":1:1:"), std::string::npos) << stmt << "\n" << out;
        EXPECT_NE(out.find("is empty, as in OpenSCAD"), std::string::npos) << stmt << "\n" << out;
        EXPECT_TRUE(all_background(dir.file("i.pfm"))) << stmt;
    }
    // Beside a real cube, only the real cube is drawn, with its own id (1: the second primitive).
    write_file(dir.file("u.csg"), "union() {\n  cube(-1);\n  cube(1);\n}\n");
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + dir.file("u.csg") + " --size 16x16 --force -o " + dir.file("o.png") +
                                    " --ids " + dir.file("i.pfm"), &out), 0) << out;
    PfmImage ids;
    ASSERT_TRUE(read_pfm(dir.file("i.pfm"), ids).ok);
    size_t hits = 0;
    for (float v : ids.data) {
        EXPECT_TRUE(v == -1.0f || v == 1.0f) << v;
        hits += v == 1.0f;
    }
    EXPECT_GT(hits, 0u);
}

// A singular multmatrix (a scale by 0) has no volume. OpenSCAD warns and drops the object in
// CSG evaluation; csgray does the same (its STL export keeps a flat sheet, which a ray tracer
// of solids cannot show), so the result is a warning, exit 0 and an image without it.
TEST(FailurePath, SingularMatricesMakeTheirChildrenEmptyWithAWarning) {
    test::TempDir dir;
    write_file(dir.file("s.csg"), "multmatrix([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n  cube(1);\n}\n");
    std::string out;
    ASSERT_EQ(test::run_command(test::csgray_binary() + " render " + dir.file("s.csg") + " --size 16x16 -o " + dir.file("o.png") +
                                    " --ids " + dir.file("i.pfm"), &out), 0) << out;
    EXPECT_NE(out.find(dir.file("s.csg") + ":1:1:"), std::string::npos) << out;
    EXPECT_NE(out.find("singular"), std::string::npos) << out;
    EXPECT_TRUE(all_background(dir.file("i.pfm")));
}

}  // namespace
}  // namespace csgray

namespace csgray {
namespace {

// A scene bigger than the device's shader storage blocks (GL_MAX_SHADER_STORAGE_BLOCK_SIZE) is
// refused with the sizes and the CPU renderer named. CSGRAY_GPU_MAX_STORAGE_BYTES lowers the
// device's limit so that a small scene stands for one of gigabytes.
TEST(FailurePath, ASceneBeyondTheGpuBufferLimitIsRefused) {
    CSGRAY_SKIP_WITHOUT_GPU();
    test::TempDir dir;
    std::string many = "union() {\n";
    for (int i = 0; i < 200; ++i) many += "  multmatrix([[1, 0, 0, " + std::to_string(2 * i) + "], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) cube(1);\n";
    write_file(dir.file("m.csg"), many + "}\n");
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --renderer gpu --size 8x8 -o " + dir.file("o.png"), {"m.csg"},
                         {"more than this device's shader storage block limit of 4096", "--renderer cpu"},
                         "CSGRAY_GPU_MAX_STORAGE_BYTES=4096");
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --renderer gpu --size 8x8 -o " + dir.file("o.png"), {"m.csg"},
                         {"cannot hold one ray", "--renderer cpu"}, "CSGRAY_GPU_MAX_STORAGE_BYTES=1");
}

}  // namespace
}  // namespace csgray
