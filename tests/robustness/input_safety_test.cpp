// Inputs that are not regular files, and model names that look like options: each refused or
// handled through the real csgray binary, with the exit code, the message and the folder checked
// (docs/robustness.md, "Inputs").
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "robustness_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;
using test::expect_clean_failure;
using test::read_file;
using test::run_command;
using test::write_file;

const char* kCube = "cube(size = [1, 1, 1], center = false);\n";

// `timeout` around every run: were the FIFO opened blocking, the test would fail at 20 s
// instead of hanging the suite.
std::string bounded(const std::string& args) { return "timeout -k 5 20 " + test::csgray_binary() + " " + args; }

TEST(InputSafety, AFifoOfEveryFormatIsRefusedAtOnce) {
    test::TempDir dir;
    for (const char* name : {"m.csg", "m.csgb", "m.json", "m.scad", "m.FCStd"}) {
        ASSERT_EQ(::mkfifo(dir.file(name).c_str(), 0600), 0) << name;
        for (const std::string command : {"info", "convert"}) {
            std::string args = command + " " + dir.file(name);
            if (command == "convert") args += " " + dir.file("out.json");
            std::string out;
            // No writer ever opens the FIFO: a blocking open or read would never return.
            int rc = run_command(bounded(args), &out);
            EXPECT_EQ(rc, 2) << args << "\n" << out;
            EXPECT_NE(out.find("FIFO"), std::string::npos) << args << "\n" << out;
            EXPECT_NE(out.find(name), std::string::npos) << "names the file: " << out;
        }
        struct stat st {};
        ASSERT_EQ(::lstat(dir.file(name).c_str(), &st), 0);
        EXPECT_TRUE(S_ISFIFO(st.st_mode)) << name << " is still the FIFO it was";
        EXPECT_EQ(test::stray_files(dir, {"m.csg", "m.csgb", "m.json", "m.scad", "m.FCStd"}).size(), 0u)
            << test::joined(test::stray_files(dir, {"m.csg", "m.csgb", "m.json", "m.scad", "m.FCStd"}));
        fs::remove(dir.file(name));
    }
}

TEST(InputSafety, AFolderOrADeviceIsRefusedByName) {
    test::TempDir dir;
    fs::create_directory(dir.file("m.csg"));
    expect_clean_failure(dir, "info " + dir.file("m.csg"), {"m.csg"}, {"m.csg", "a folder, not a regular file"});
    // /dev/zero never ends: read as a file it would only stop at the size limit. Named by a
    // link with a model's extension, as the format is chosen by extension.
    fs::create_symlink("/dev/zero", dir.file("zero.csgb"));
    expect_clean_failure(dir, "convert " + dir.file("zero.csgb") + " " + dir.file("out.csg"), {"m.csg", "zero.csgb"},
                         {"zero.csgb", "a character device, not a regular file"});
}

// A fake openscad that records its arguments and writes a one-cube .csg wherever -o points.
std::string fake_openscad(const test::TempDir& dir) {
    const std::string path = dir.file("fake-openscad.sh");
    write_file(path,
               "#!/bin/sh\n"
               "printf '%s\\n' \"$@\" > \"" + dir.file("argv.txt") + "\"\n"
               "out=\n"
               "while [ $# -gt 0 ]; do\n"
               "  case \"$1\" in -o) out=\"$2\"; shift;; esac\n"
               "  shift\n"
               "done\n"
               "[ -n \"$out\" ] && printf 'cube(size = [1, 1, 1], center = false);\\n' > \"$out\"\n");
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
}

TEST(InputSafety, AModelNamedLikeAnOptionReachesOpenscadAsAFile) {
    test::TempDir dir;
    const std::string fake = fake_openscad(dir);
    for (const std::string name : {"-o.scad", "--info.scad"}) {
        write_file(dir.file(name), kCube);
        std::string out;
        // "--" ends csgray's own options; the name then goes on to openscad.
        ASSERT_EQ(run_command("cd " + dir.path() + " && " + bounded("info --no-cache --openscad " + fake + " -- " + name), &out), 0)
            << out;
        EXPECT_NE(out.find("primitives"), std::string::npos) << out;
        const std::vector<std::string> argv = lines_of(read_file(dir.file("argv.txt")));
        ASSERT_FALSE(argv.empty());
        EXPECT_EQ(argv.back(), "./" + name) << "the model is the last argument, made a path";
        // Every argument that starts with '-' is one csgray meant as an option.
        for (const std::string& a : argv)
            if (!a.empty() && a[0] == '-') {
                EXPECT_TRUE(a == "-o" || a == "-D" || a == "--export-format") << a;
            }
        EXPECT_EQ(read_file(dir.file(name)), kCube) << "the model is unchanged";
        fs::remove(dir.file(name));
    }
    EXPECT_EQ(test::stray_files(dir, {"fake-openscad.sh", "argv.txt"}).size(), 0u)
        << test::joined(test::stray_files(dir, {"fake-openscad.sh", "argv.txt"}));
}

TEST(InputSafety, AModelNamedLikeAnOptionIsReadByTheRealOpenscad) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    write_file(dir.file("-o.scad"), kCube);
    std::string out;
    ASSERT_EQ(run_command("cd " + dir.path() + " && " + bounded("info --no-cache -- -o.scad"), &out), 0) << out;
    EXPECT_NE(out.find("primitives"), std::string::npos) << out;
    // The openscad renderer's STL export takes the same path.
    ASSERT_EQ(run_command("cd " + dir.path() + " && " +
                              bounded("render --renderer openscad --size 16x12 -o out.png -- -o.scad"),
                          &out),
              0)
        << out;
    EXPECT_EQ(read_file(dir.file("-o.scad")), kCube);
    EXPECT_EQ(test::stray_files(dir, {"-o.scad", "out.png"}).size(), 0u) << test::joined(test::stray_files(dir, {"-o.scad", "out.png"}));
}

}  // namespace
}  // namespace csgray
