// csgray stopped part-way, from the real binary on a fake slow openscad or freecadcmd: SIGINT
// and SIGTERM exit 130 and 143 with no temporary file next to the output, no scratch folder in
// TMPDIR, and no process of the child's group alive; kill -9 of csgray takes its child along.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>

#include "child_support.h"
#include "robustness_support.h"

extern char** environ;

namespace csgray {
namespace {

namespace fs = std::filesystem;
using test::alive;
using test::eventually;
using test::read_pid;

// csgray ARGS with TMPDIR=`tmpdir`, output into `log`; returns its pid.
pid_t start_csgray(const std::vector<std::string>& args, const std::string& tmpdir, const std::string& log) {
    std::vector<std::string> argv{test::csgray_binary()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> a;
    for (auto& s : argv) a.push_back(s.data());
    a.push_back(nullptr);
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::string(*e).rfind("TMPDIR=", 0) != 0) env.push_back(*e);
    env.push_back("TMPDIR=" + tmpdir);
    std::vector<char*> envp;
    for (auto& s : env) envp.push_back(s.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = -1;
    int rc = posix_spawn(&pid, a[0], &fa, nullptr, a.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : -1;
}

int wait_exit(pid_t pid, bool& signaled) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    signaled = WIFSIGNALED(status);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

struct Layout {
    test::TempDir root;
    std::string bin = root.file("bin"), tmp = root.file("tmp"), work = root.file("work");
    Layout() {
        fs::create_directory(bin);
        fs::create_directory(tmp);
        fs::create_directory(work);
    }
};

std::vector<std::string> names_in(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
}

// Stops csgray with `sig` once the fake `tag` is running; checks exit code and cleanup.
void stop_and_check(const Layout& l, const test::TempDir& fakes, const std::string& tag, const std::vector<std::string>& args,
                    int sig, const std::vector<std::string>& inputs, const std::string& log) {
    const pid_t csgray = start_csgray(args, l.tmp, log);
    ASSERT_GT(csgray, 0);
    const bool started = eventually([&] { return fs::exists(fakes.file(tag + ".ready")); }, 10);
    if (!started) kill(csgray, SIGKILL);
    ASSERT_TRUE(started) << "the fake never ran:\n" << test::read_file(log);
    const pid_t child = read_pid(fakes.file(tag + ".child")), grandchild = read_pid(fakes.file(tag + ".grandchild"));
    ASSERT_TRUE(alive(child));
    EXPECT_EQ(test::process_group(grandchild), child) << "the child's helper is in the child's group";
    ASSERT_EQ(kill(csgray, sig), 0);
    bool signaled = false;
    EXPECT_EQ(wait_exit(csgray, signaled), 128 + sig) << test::read_file(log);
    EXPECT_FALSE(signaled);
    EXPECT_NE(test::read_file(log).find("csgray: stopped by"), std::string::npos) << test::read_file(log);
    EXPECT_TRUE(eventually([&] { return !alive(child) && !alive(grandchild); })) << "a child outlived csgray";
    EXPECT_TRUE(names_in(l.tmp).empty()) << "left in TMPDIR: " << (names_in(l.tmp).empty() ? "" : names_in(l.tmp)[0]);
    std::vector<std::string> left = names_in(l.work);
    std::sort(left.begin(), left.end());
    std::vector<std::string> want = inputs;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(left, want) << "a temporary or an output was left next to the output";
}

TEST(SignalCleanup, SigintDuringConvertOfScadRemovesTheScratchFolderAndStopsOpenscad) {
    Layout l;
    const test::TempDir& fakes = l.root;
    test::write_file(l.work + "/m.scad", "cube(1);\n");
    const std::string fake = test::slow_program(fakes, "scad");
    stop_and_check(l, fakes, "scad", {"convert", l.work + "/m.scad", l.work + "/o.csg", "--openscad", fake}, SIGINT,
                   {"m.scad"}, l.root.file("log"));
}

TEST(SignalCleanup, SigtermDuringScadRenderExits143) {
    Layout l;
    test::write_file(l.work + "/m.scad", "cube(1);\n");
    const std::string fake = test::slow_program(l.root, "scad");
    stop_and_check(l, l.root, "scad", {"render", l.work + "/m.scad", "--size", "8x8", "-o", l.work + "/o.png", "--openscad", fake},
                   SIGTERM, {"m.scad"}, l.root.file("log"));
}

TEST(SignalCleanup, SigtermDuringVerifyStopsFreecadcmdAndItsChildren) {
    Layout l;
    test::write_file(l.work + "/m.csg", "cube(1);\n");
    const std::string fake = test::slow_program(l.root, "fc");
    // The candidate file that --verify checks beside the output is pipeline/verified_save's to
    // register; this checks the freecadcmd side: its scratch folder and its process group.
    const pid_t csgray = start_csgray({"convert", l.work + "/m.csg", l.work + "/o.FCStd", "--verify", "--freecadcmd", fake}, l.tmp,
                                      l.root.file("log"));
    ASSERT_GT(csgray, 0);
    ASSERT_TRUE(eventually([&] { return fs::exists(l.root.file("fc.ready")); }, 10)) << test::read_file(l.root.file("log"));
    const pid_t child = read_pid(l.root.file("fc.child")), grandchild = read_pid(l.root.file("fc.grandchild"));
    ASSERT_EQ(kill(csgray, SIGTERM), 0);
    bool signaled = false;
    EXPECT_EQ(wait_exit(csgray, signaled), 143);
    EXPECT_TRUE(eventually([&] { return !alive(child) && !alive(grandchild); }));
    EXPECT_TRUE(names_in(l.tmp).empty());
    for (const std::string& n : names_in(l.work)) {
        EXPECT_EQ(n.find(".tmp-"), std::string::npos) << n;
        EXPECT_NE(n, "o.FCStd");
    }
}

TEST(SignalCleanup, KillNineOfCsgrayKillsItsChild) {
    Layout l;
    test::write_file(l.work + "/m.scad", "cube(1);\n");
    // exec: the sleeping process is the direct child itself, which PR_SET_PDEATHSIG reaches.
    const std::string fake =
        test::write_script(l.root, "k9.sh", "echo $$ > " + l.root.file("k9.child") + "\ntouch " + l.root.file("k9.ready") +
                                                "\nexec sleep 30\n");
    const pid_t csgray = start_csgray({"render", l.work + "/m.scad", "-o", l.work + "/o.png", "--openscad", fake}, l.tmp,
                                      l.root.file("log"));
    ASSERT_GT(csgray, 0);
    ASSERT_TRUE(eventually([&] { return fs::exists(l.root.file("k9.ready")); }, 10)) << test::read_file(l.root.file("log"));
    const pid_t child = read_pid(l.root.file("k9.child"));
    ASSERT_TRUE(alive(child));
    ASSERT_EQ(kill(csgray, SIGKILL), 0);
    bool signaled = false;
    EXPECT_EQ(wait_exit(csgray, signaled), -SIGKILL);
    EXPECT_TRUE(eventually([&] { return !alive(child); })) << "the child outlived csgray's kill -9";
}

}  // namespace
}  // namespace csgray
