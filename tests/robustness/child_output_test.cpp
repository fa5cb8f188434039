// What a child program wrote is checked before csgray uses it: openscad exiting 0 with an empty
// or cut-off export (a full disk or TMPDIR) is an error naming the program and the export, never
// an empty or partial model, and never an output file.
#include <gtest/gtest.h>

#include <filesystem>

#include "child_support.h"
#include "robustness_support.h"

namespace csgray {
namespace {

using test::expect_clean_failure;
using test::write_file;

// A fake openscad that writes `bytes` (printf format) to the file after -o and exits 0.
std::string fake_export(const test::TempDir& dir, const std::string& name, const std::string& bytes,
                        const std::string& says = "") {
    return test::write_script(dir, name,
                              "while [ $# -gt 0 ]; do if [ \"$1\" = -o ]; then out=\"$2\"; shift; fi; shift; done\n"
                              "printf '" + bytes + "' > \"$out\"\n" +
                                  (says.empty() ? "" : "echo '" + says + "' >&2\n") + "exit 0\n");
}

TEST(ChildOutput, AnEmptyCsgExportIsAnErrorNotAnEmptyModel) {
    test::TempDir dir;
    write_file(dir.file("m.scad"), "cube(1);\n");
    const std::string fake = fake_export(dir, "empty.sh", "");
    const std::set<std::string> inputs{"m.scad", "empty.sh"};
    expect_clean_failure(dir, "convert " + dir.file("m.scad") + " " + dir.file("o.csg") + " --openscad " + fake, inputs,
                         {dir.file("m.scad"), fake + " wrote an empty export", "model.csg", "full?"});
    expect_clean_failure(dir, "render " + dir.file("m.scad") + " --size 8x8 -o " + dir.file("o.png") + " --openscad " + fake, inputs,
                         {fake + " wrote an empty export"});
}

TEST(ChildOutput, AnEmptyExportThatOpenscadCallsEmptyIsAnEmptyModel) {
    test::TempDir dir;
    write_file(dir.file("m.scad"), "\n");
    const std::string fake = fake_export(dir, "said.sh", "", "Current top level object is empty.");
    std::string out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " convert " + dir.file("m.scad") + " " + dir.file("o.csg") +
                                    " --openscad " + fake, &out), 0) << out;
}

// The real openscad's export of an empty program is one newline, which the check accepts.
TEST(ChildOutput, TheRealOpenscadsEmptyExportIsAnEmptyModel) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    write_file(dir.file("m.scad"), "x = 1;\n");
    std::string out;
    EXPECT_EQ(test::run_command(test::csgray_binary() + " convert " + dir.file("m.scad") + " " + dir.file("o.csg"), &out), 0) << out;
    EXPECT_TRUE(std::filesystem::exists(dir.file("o.csg"))) << out;
}

TEST(ChildOutput, ACutOffCsgExportIsAnError) {
    test::TempDir dir;
    write_file(dir.file("m.scad"), "cube(1);\n");
    // Cut inside a statement: no final newline.
    const std::string cut = fake_export(dir, "cut.sh", "cube(size = [1, 1, 1], cen");
    // Cut after a whole line, inside a block: the parse does not reach the block's end.
    const std::string open = fake_export(dir, "open.sh", "group() {\\n\\tcube(size = [1, 1, 1], center = false);\\n");
    const std::set<std::string> inputs{"m.scad", "cut.sh", "open.sh"};
    expect_clean_failure(dir, "convert " + dir.file("m.scad") + " " + dir.file("o.csg") + " --openscad " + cut, inputs,
                         {dir.file("m.scad"), cut + "'s export", "is cut off (26 bytes"});
    expect_clean_failure(dir, "convert " + dir.file("m.scad") + " " + dir.file("o.csg") + " --openscad " + open, inputs,
                         {dir.file("m.scad") + " (exported .csg)"});
}

TEST(ChildOutput, AnEmptyOrShortStlExportIsAnError) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), "cube(size = [1, 1, 1], center = false);\n");
    // 84-byte header declaring 12 triangles, then only one 50-byte record.
    std::string header = "OpenSCAD Model\\n";
    for (int i = 15; i < 80; ++i) header += "\\000";
    header += "\\014\\000\\000\\000";
    std::string record;
    for (int i = 0; i < 50; ++i) record += "\\000";
    const std::string empty = fake_export(dir, "empty.sh", "");
    const std::string tiny = fake_export(dir, "tiny.sh", "OpenSCAD");
    const std::string short_ = fake_export(dir, "short.sh", header + record);
    const std::set<std::string> inputs{"m.csg", "empty.sh", "tiny.sh", "short.sh"};
    const std::string render = "render " + dir.file("m.csg") + " --renderer openscad --size 8x8 -o " + dir.file("o.png") + " --openscad ";
    expect_clean_failure(dir, render + empty, inputs, {dir.file("m.csg"), empty + " wrote an empty STL export"});
    expect_clean_failure(dir, render + tiny, inputs, {tiny + "'s STL export", "8 bytes, less than a binary STL's 84-byte header"});
    expect_clean_failure(dir, render + short_, inputs, {"declares 12 triangles (684 bytes) but has 134 bytes"});
}

// freecadcmd's report of `--verify`: empty or cut off is not a check that passed.
TEST(ChildOutput, AnEmptyOrCutOffFreecadReportIsAnError) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), "cube(1);\n");
    const std::string empty = test::write_script(dir, "empty.sh", ": > \"$CSGRAY_RESULT\"\n");
    const std::string cut = test::write_script(dir, "cut.sh", "printf '{\"objects\": 3, \"err' > \"$CSGRAY_RESULT\"\n");
    const std::set<std::string> inputs{"m.csg", "empty.sh", "cut.sh"};
    const std::string convert = "convert " + dir.file("m.csg") + " " + dir.file("o.FCStd") + " --verify --freecadcmd ";
    expect_clean_failure(dir, convert + empty, inputs, {dir.file("o.FCStd"), empty + " exited with status 0", "result.json is empty"});
    expect_clean_failure(dir, convert + cut, inputs, {cut + " exited with status 0", "result.json is cut off or not JSON (19 bytes)"});
}

}  // namespace
}  // namespace csgray
