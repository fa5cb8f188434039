// The one output rule (core/output_target.h) through the real csgray binary: outputs never
// destroy an input (symbolic and hard links included), devices and FIFOs are written in place,
// "-" is standard output, an existing file is replaced only with --force, and a second writer
// racing for one name fails instead of replacing the first's file. Each case checks the exit
// code, the message, the input's bytes and the folder (docs/robustness.md, "Outputs").
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "core/output_target.h"
#include "robustness_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;
using test::expect_clean_failure;
using test::read_file;
using test::run_command;
using test::write_file;

const char* kModel = "difference() {\n  cube(size = [2, 2, 2], center = true);\n  sphere(r = 1.3);\n}\n";
const char* kOther = "cube(size = [1, 2, 3], center = false);\n";

std::string csgray(const std::string& args) { return "timeout -k 5 60 " + test::csgray_binary() + " " + args; }

// `command` with its standard output to `file`; its stderr stays what run_command captures.
std::string stdout_to(const std::string& command, const std::string& file) { return "{ " + command + " > " + file + "; }"; }

bool is_png(const std::string& bytes) { return bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

TEST(OutputSafety, RenderNeverWritesOverItsInput) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    fs::create_symlink(dir.file("m.csg"), dir.file("link.csg"));
    fs::create_hard_link(dir.file("m.csg"), dir.file("hard.csg"));
    const std::set<std::string> inputs{"m.csg", "link.csg", "hard.csg"};
    const std::string render = "render " + dir.file("m.csg") + " --size 16x12 ";
    // Every output flag, every name of the input, with and without --force.
    int run = 0;
    for (const std::string flag : {"-o", "--depth", "--normals", "--ids"})
        for (const std::string name : {"m.csg", "link.csg", "hard.csg"}) {
            const std::string force = run++ % 2 ? " --force" : "";
            expect_clean_failure(dir, render + flag + " " + dir.file(name) + force, inputs,
                                 {name, "is the input file", "never writes over its input"});
            EXPECT_EQ(read_file(dir.file("m.csg")), kModel) << flag << " " << name << force;
        }
    // "./m.csg" from inside the folder is the same file.
    std::string out;
    EXPECT_EQ(run_command("cd " + dir.path() + " && " + csgray("render m.csg --size 16x12 --depth ./m.csg"), &out), 2) << out;
    EXPECT_EQ(read_file(dir.file("m.csg")), kModel);
    // Standard output appended to the input (">>" does not truncate it first) is the input too.
    EXPECT_EQ(run_command("{ " + csgray("render " + dir.file("m.csg") + " --size 16x12 -o -") + " >> " + dir.file("m.csg") + "; }", &out), 2)
        << out;
    EXPECT_NE(out.find("is the input file"), std::string::npos) << out;
    EXPECT_EQ(read_file(dir.file("m.csg")), kModel);
    struct stat st {};
    ASSERT_EQ(::lstat(dir.file("link.csg").c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link is still a link";
}

TEST(OutputSafety, ExistingOutputsAreReplacedOnlyWithForce) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    write_file(dir.file("old.png"), "keep me");
    ::chmod(dir.file("old.png").c_str(), 0640);
    std::set<std::string> files{"m.csg", "old.png"};
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --size 16x12 -o " + dir.file("old.png"), files,
                         {"old.png", "output exists; pass --force to replace it"});
    EXPECT_EQ(read_file(dir.file("old.png")), "keep me");
    // Refused before the work: one existing output among new ones leaves all of them unwritten.
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --size 16x12 --depth " + dir.file("d.pfm") + " -o " + dir.file("old.png"),
                         files, {"old.png", "--force"});
    // Two outputs that are one file.
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --size 16x12 -o " + dir.file("a.png") + " --ids " + dir.file("a.png"),
                         files, {"two outputs are the same file"});
    std::string out;
    ASSERT_EQ(run_command(csgray("render " + dir.file("m.csg") + " --size 16x12 --force -o " + dir.file("old.png")), &out), 0) << out;
    EXPECT_TRUE(is_png(read_file(dir.file("old.png"))));
    struct stat st {};
    ASSERT_EQ(::stat(dir.file("old.png").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u) << "a replaced file keeps its permissions";
    EXPECT_TRUE(test::stray_files(dir, files).empty()) << test::joined(test::stray_files(dir, files));
}

// The viewer's screenshot is checked before any window opens (no display needed for the refusals).
TEST(OutputSafety, ViewScreenshotFollowsTheRule) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    write_file(dir.file("old.png"), "keep me");
    const std::set<std::string> files{"m.csg", "old.png"};
    const std::string view = "view " + dir.file("m.csg") + " --frames 1 --screenshot ";
    expect_clean_failure(dir, view + dir.file("old.png"), files, {"old.png", "output exists; pass --force to replace it"});
    EXPECT_EQ(read_file(dir.file("old.png")), "keep me");
    expect_clean_failure(dir, view + dir.file("m.csg") + " --force", files, {"m.csg", "is the input file"});
    EXPECT_EQ(read_file(dir.file("m.csg")), kModel);
}

TEST(OutputSafety, DashWritesToStandardOutput) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    // PNG for render, as openscad -o - writes it; the messages stay on stderr.
    ASSERT_EQ(run_command(stdout_to(csgray("render " + dir.file("m.csg") + " --size 16x12 -o -"), dir.file("s.png")), &out), 0) << out;
    EXPECT_TRUE(is_png(read_file(dir.file("s.png"))));
    // A text format for convert, chosen by --to.
    ASSERT_EQ(run_command(stdout_to(csgray("convert " + dir.file("m.csg") + " - --to json"), dir.file("s.json")), &out), 0) << out;
    EXPECT_NE(read_file(dir.file("s.json")).find("\"sphere\""), std::string::npos) << read_file(dir.file("s.json"));
    const std::set<std::string> files{"m.csg", "s.png", "s.json"};
    // Without --to there is no extension to go by; a binary format is not written to a stream.
    // (stdout to a file of its own: the captured output is stderr's.)
    const std::string junk = dir.file("junk.out");
    EXPECT_EQ(run_command(stdout_to(csgray("convert " + dir.file("m.csg") + " -"), junk), &out), 3) << out;
    EXPECT_NE(out.find("needs the format: add --to"), std::string::npos) << out;
    EXPECT_EQ(run_command(stdout_to(csgray("convert " + dir.file("m.csg") + " - --to csgb"), junk), &out), 3) << out;
    EXPECT_NE(out.find("binary format"), std::string::npos) << out;
    // --stats prints to standard output too: the two cannot share it.
    EXPECT_EQ(run_command(stdout_to(csgray("render " + dir.file("m.csg") + " --size 16x12 --stats -o -"), junk), &out), 3) << out;
    EXPECT_NE(out.find("--stats"), std::string::npos) << out;
    EXPECT_EQ(read_file(dir.file("junk.out")), "") << "nothing reached standard output";
    fs::remove(dir.file("junk.out"));
    EXPECT_TRUE(test::stray_files(dir, files).empty()) << test::joined(test::stray_files(dir, files));
}

TEST(OutputSafety, DevicesAndFifosAreWrittenInPlaceNeverReplaced) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    // /dev/null stays the device (a rename over it would need root; a file in its place is worse).
    ASSERT_EQ(run_command(csgray("render " + dir.file("m.csg") + " --size 16x12 -o /dev/null --depth /dev/null"), &out), 0) << out;
    ASSERT_EQ(run_command(csgray("convert " + dir.file("m.csg") + " /dev/null --to csg"), &out), 0) << out;
    struct stat st {};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    // /dev/stdout is the caller's stream: a file the shell opened is written, not replaced.
    ASSERT_EQ(run_command(stdout_to(csgray("render " + dir.file("m.csg") + " --size 16x12 -o /dev/stdout"), dir.file("s.png")), &out), 0)
        << out;
    EXPECT_TRUE(is_png(read_file(dir.file("s.png"))));
    // A FIFO with a reader gets the bytes; one with no reader is an error, not a hang.
    ASSERT_EQ(::mkfifo(dir.file("pipe.csg").c_str(), 0600), 0);
    {
        // This test is the reader (opened first, so the order is fixed); the .csg text fits the
        // pipe's buffer.
        const int reader = ::open(dir.file("pipe.csg").c_str(), O_RDONLY | O_NONBLOCK);
        ASSERT_GE(reader, 0);
        ASSERT_EQ(run_command(csgray("convert " + dir.file("m.csg") + " " + dir.file("pipe.csg") + " --to csg"), &out), 0) << out;
        char buf[4096];
        const ssize_t n = ::read(reader, buf, sizeof buf);
        ::close(reader);
        ASSERT_GT(n, 0);
        EXPECT_NE(std::string(buf, size_t(n)).find("sphere"), std::string::npos);
    }
    std::set<std::string> files{"m.csg", "s.png", "pipe.csg"};
    expect_clean_failure(dir, "convert " + dir.file("m.csg") + " " + dir.file("pipe.csg"), files,
                         {"pipe.csg", "no program is reading it"});
    ASSERT_EQ(::lstat(dir.file("pipe.csg").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO is still a FIFO";
    // A folder is refused by name.
    fs::create_directory(dir.file("out.png"));
    files.insert("out.png");
    expect_clean_failure(dir, "render " + dir.file("m.csg") + " --size 16x12 --force -o " + dir.file("out.png"), files,
                         {"out.png", "a folder"});
    EXPECT_TRUE(fs::is_empty(dir.file("out.png")));
}

// The no-replace publish itself: a file that appears after the check (another csgray, or any
// program) is not replaced, and the temporary file is removed.
TEST(OutputSafety, AFileThatAppearsAfterTheCheckIsNotReplaced) {
    test::TempDir dir;
    const std::string target = dir.file("out.json");
    OutputRule rule;
    OutputTarget resolved;
    ASSERT_TRUE(resolve_output(target, rule, resolved).ok);
    write_file(target, "the other writer's file");
    Status st = write_output(target, "ours", rule);
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("output exists; pass --force"), std::string::npos) << st.to_string();
    EXPECT_EQ(read_file(target), "the other writer's file");
    EXPECT_TRUE(test::stray_files(dir, {"out.json"}).empty()) << test::joined(test::stray_files(dir, {"out.json"}));
    rule.force = true;
    ASSERT_TRUE(write_output(target, "ours", rule).ok);
    EXPECT_EQ(read_file(target), "ours");
}

TEST(OutputSafety, TwoConvertsToOneNameLeaveOneWholeFile) {
    test::TempDir dir;
    write_file(dir.file("a.csg"), kModel);
    write_file(dir.file("b.csg"), kOther);
    std::string out;
    // What each would write alone, for comparing.
    ASSERT_EQ(run_command(csgray("convert " + dir.file("a.csg") + " " + dir.file("a.json")), &out), 0) << out;
    ASSERT_EQ(run_command(csgray("convert " + dir.file("b.csg") + " " + dir.file("b.json")), &out), 0) << out;
    const std::set<std::string> files{"a.csg", "b.csg", "a.json", "b.json", "out.json"};
    for (int round = 0; round < 5; ++round) {
        fs::remove(dir.file("out.json"));
        // Both at once; whichever publishes second must fail, however they interleave.
        const std::string a = csgray("convert " + dir.file("a.csg") + " " + dir.file("out.json"));
        const std::string b = csgray("convert " + dir.file("b.csg") + " " + dir.file("out.json"));
        ASSERT_EQ(run_command("(" + a + " & pa=$!; " + b + " & pb=$!; wait $pa; ra=$?; wait $pb; rb=$?; echo \"rc $ra $rb\")", &out), 0)
            << out;
        const bool a_won = out.find("rc 0 2") != std::string::npos, b_won = out.find("rc 2 0") != std::string::npos;
        EXPECT_TRUE(a_won || b_won) << "exactly one succeeds:\n" << out;
        EXPECT_NE(out.find("output exists; pass --force to replace it"), std::string::npos) << out;
        // The published file is whole: one writer's exact bytes (the header names its source).
        auto body = [](std::string s) { return s.substr(s.find('\n') + 1); };
        const std::string got = read_file(dir.file("out.json"));
        EXPECT_TRUE(got == read_file(dir.file(a_won ? "a.json" : "b.json")) ||
                    body(got) == body(read_file(dir.file(a_won ? "a.json" : "b.json"))))
            << got;
        EXPECT_TRUE(test::stray_files(dir, files).empty()) << test::joined(test::stray_files(dir, files));
    }
}

TEST(OutputSafety, TheSizeCapNamesTheLimitAndTheFlag) {
    test::TempDir dir;
    write_file(dir.file("m.csg"), kModel);
    std::string out;
    EXPECT_EQ(run_command(csgray("render " + dir.file("m.csg") + " --size 16384x16384 -o " + dir.file("o.png")), &out), 3) << out;
    EXPECT_NE(out.find("--size 16384x16384 is 268435456 pixels"), std::string::npos) << out;
    EXPECT_NE(out.find("67108864"), std::string::npos) << out;
    EXPECT_EQ(out.find("expects WxH"), std::string::npos) << "the shape was right: " << out;
    EXPECT_EQ(run_command(csgray("render " + dir.file("m.csg") + " --size 40000x2 -o " + dir.file("o.png")), &out), 3) << out;
    EXPECT_NE(out.find("each side must be 1 to 32768 pixels"), std::string::npos) << out;
    EXPECT_EQ(run_command(csgray("render " + dir.file("m.csg") + " --size 12 -o " + dir.file("o.png")), &out), 3) << out;
    EXPECT_NE(out.find("expects WxH"), std::string::npos) << out;
    EXPECT_EQ(run_command(csgray("render " + dir.file("m.csg") + " --imgsize=16384,16384 -o " + dir.file("o.png")), &out), 3) << out;
    EXPECT_NE(out.find("--imgsize 16384,16384 is more than csgray's limit of 67108864 pixels"), std::string::npos) << out;
    EXPECT_TRUE(test::stray_files(dir, {"m.csg"}).empty());
}

// A fake openscad that never finishes (exec: the stopped child is the one that sleeps).
std::string stalling_openscad(const test::TempDir& dir) {
    const std::string path = dir.file("stall.sh");
    write_file(path, "#!/bin/sh\nexec sleep 60\n");
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

TEST(OutputSafety, OpenscadTimeoutReachesEveryRun) {
    test::TempDir dir;
    write_file(dir.file("m.scad"), kOther);
    write_file(dir.file("m.csg"), kModel);
    const std::string fake = stalling_openscad(dir);
    const std::set<std::string> files{"m.scad", "m.csg", "stall.sh"};
    // The .scad export (120 s by default).
    expect_clean_failure(dir, "info --no-cache --openscad " + fake + " --openscad-timeout 1 " + dir.file("m.scad"), files,
                         {"m.scad", "did not finish within 1 s", "--openscad-timeout"});
    // The openscad renderer's CGAL render, which otherwise gets at least 900 s.
    expect_clean_failure(dir,
                         "render --renderer openscad --openscad " + fake + " --openscad-timeout 1 --size 8x6 " + dir.file("m.csg") +
                             " -o " + dir.file("o.png"),
                         files, {"did not finish within 1 s", "--openscad-timeout"});
    std::string out;
    EXPECT_EQ(run_command(csgray("info --openscad-timeout 0 " + dir.file("m.csg")), &out), 3) << out;
}

// Help and README say what the code does: every writing command has --force, - is standard
// output, and --openscad-timeout is on every command that reads a model.
TEST(OutputSafety, HelpDescribesTheRule) {
    auto help = [](const std::string& command) {
        std::string out;
        EXPECT_EQ(run_command(test::csgray_binary() + " " + command + " --help", &out), 0) << out;
        return out;
    };
    for (const std::string command : {"render", "convert", "scene"})
        EXPECT_NE(help(command).find("--force"), std::string::npos) << command;
    EXPECT_NE(help("render").find("- writes it to standard output"), std::string::npos);
    EXPECT_NE(help("convert").find("- for standard output"), std::string::npos);
    for (const std::string command : {"render", "convert", "info", "view", "compare", "bench"})
        EXPECT_NE(help(command).find("--openscad-timeout"), std::string::npos) << command;
    const std::string readme = read_file(test::source_path("README.md"));
    EXPECT_NE(readme.find("--openscad-timeout"), std::string::npos);
    EXPECT_NE(readme.find("docs/robustness.md"), std::string::npos);
    const std::string doc = read_file(test::source_path("docs/robustness.md"));
    for (const char* name : {"AFifoOfEveryFormatIsRefusedAtOnce", "AModelNamedLikeAnOptionReachesOpenscadAsAFile",
                             "RenderNeverWritesOverItsInput", "DevicesAndFifosAreWrittenInPlaceNeverReplaced",
                             "TwoConvertsToOneNameLeaveOneWholeFile", "TheSizeCapNamesTheLimitAndTheFlag",
                             "OpenscadTimeoutReachesEveryRun"})
        EXPECT_NE(doc.find(name), std::string::npos) << "docs/robustness.md names " << name;
}

}  // namespace
}  // namespace csgray
