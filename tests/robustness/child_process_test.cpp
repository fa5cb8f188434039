// run_child (core/child_process.h) as the programs it runs see it: their own process group,
// nothing they started left running after a timeout or after they exit, exec failures named.
#include <gtest/gtest.h>

#include <filesystem>

#include "child_support.h"
#include "core/child_process.h"
#include "core/cleanup_registry.h"
#include "robustness_support.h"

namespace csgray {
namespace {

using test::alive;
using test::eventually;
using test::read_pid;
using test::write_script;

TEST(ChildProcess, TimeoutKillsTheChildAndEverythingItStarted) {
    test::TempDir dir;
    ChildProcess c;
    c.argv = {test::slow_program(dir, "slow")};
    c.timeout_seconds = 1;
    ChildResult r = run_child(c);
    EXPECT_EQ(r.outcome, ChildResult::Outcome::TimedOut);
    const pid_t child = read_pid(dir.file("slow.child")), grandchild = read_pid(dir.file("slow.grandchild"));
    ASSERT_GT(child, 0);
    ASSERT_GT(grandchild, 0);
    EXPECT_FALSE(alive(child));
    // Killed with the group (SIGKILL is immediate; the reaping by init may come a moment later).
    EXPECT_TRUE(eventually([&] { return !alive(grandchild); })) << "openscad's own child outlived the timeout";
    EXPECT_EQ(cleanup::registered_count(), 0u);
}

// End to end: a --verify whose freecadcmd hangs, with a helper of its own, is stopped at
// --verify-timeout with everything it started.
TEST(ChildProcess, ATimedOutVerifyLeavesNoProcessBehind) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), "cube(1);\n");
    const std::string fake = test::slow_program(dir, "fc");
    const std::string out = test::expect_clean_failure(
        dir, "convert " + dir.file("m.csg") + " " + dir.file("o.FCStd") + " --verify --verify-timeout 1 --freecadcmd " + fake,
        {"m.csg", "fc.sh", "fc.child", "fc.grandchild", "fc.ready"}, {"did not finish checking within 1 s"});
    const pid_t child = read_pid(dir.file("fc.child")), grandchild = read_pid(dir.file("fc.grandchild"));
    ASSERT_GT(child, 0);
    ASSERT_GT(grandchild, 0);
    EXPECT_TRUE(eventually([&] { return !alive(child) && !alive(grandchild); })) << "freecadcmd's children outlived the timeout";
}

TEST(ChildProcess, WhatTheChildLeftRunningDiesWhenItExits) {
    test::TempDir dir;
    ChildProcess c;
    c.argv = {write_script(dir, "bg.sh", "sleep 30 &\necho $! > " + dir.file("bg.pid") + "\nexit 0\n")};
    ChildResult r = run_child(c);
    EXPECT_EQ(r.outcome, ChildResult::Outcome::Exited);
    EXPECT_EQ(r.exit_code, 0);
    const pid_t bg = read_pid(dir.file("bg.pid"));
    ASSERT_GT(bg, 0);
    EXPECT_TRUE(eventually([&] { return !alive(bg); }));
}

TEST(ChildProcess, RunsInItsOwnProcessGroup) {
    test::TempDir dir;
    ChildProcess c;
    c.argv = {write_script(dir, "group.sh", "cat /proc/$$/stat > " + dir.file("stat") + "\necho $$ > " + dir.file("pid") + "\n")};
    ChildResult r = run_child(c);
    ASSERT_EQ(r.outcome, ChildResult::Outcome::Exited);
    const std::string stat = test::read_file(dir.file("stat"));
    size_t close = stat.rfind(')');
    ASSERT_NE(close, std::string::npos);
    char state = 0;
    int ppid = 0, pgrp = 0;
    ASSERT_EQ(std::sscanf(stat.c_str() + close + 1, " %c %d %d", &state, &ppid, &pgrp), 3);
    EXPECT_EQ(pgrp, read_pid(dir.file("pid"))) << "the child leads a group of its own";
    EXPECT_NE(pid_t(pgrp), getpgrp());
    EXPECT_EQ(pid_t(ppid), getpid());
}

TEST(ChildProcess, SignalMaskAndOutputsAreTheChildsOwn) {
    test::TempDir dir;
    // csgray blocks SIGINT/SIGTERM for its signal thread; a child must not inherit that.
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    ChildProcess c;
    // grep itself, not a shell (which sets its own mask): the mask exactly as exec left it.
    c.argv = {"grep", "SigBlk", "/proc/self/status"};
    c.stdout_path = dir.file("mask.txt");
    ChildResult r = run_child(c);
    c.argv = {write_script(dir, "both.sh", "echo to-stdout\necho to-stderr >&2\n")};
    c.stdout_path = c.stderr_path = dir.file("both.txt");
    ChildResult both = run_child(c);
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    ASSERT_EQ(r.outcome, ChildResult::Outcome::Exited);
    const std::string mask = test::read_file(dir.file("mask.txt"));
    EXPECT_NE(mask.find("SigBlk:\t0000000000000000"), std::string::npos) << mask;
    ASSERT_EQ(both.outcome, ChildResult::Outcome::Exited);
    EXPECT_EQ(test::read_file(dir.file("both.txt")), "to-stdout\nto-stderr\n");
}

// csgray started with standard streams closed (`csgray ... <&- >&-`): the descriptors
// opened for the child land on 0-2 and must still reach the child as its stdout and stderr.
TEST(ChildProcess, OutputsArriveWhenCsgraysOwnStreamsAreClosed) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"), "cube(1);\n");
    // A fake freecadcmd that prints on both streams and fails: csgray's error quotes what it
    // printed, so the quote shows what reached the child's stdout and stderr.
    const std::string fake = write_script(dir, "fc.sh", "echo out-line; echo err-line >&2; exit 1\n");
    std::string out;
    // csgray's stdin and stdout closed, its stderr (where the error goes) into err.txt.
    const int rc = test::run_command("sh -c '" + test::csgray_binary() + " convert " + dir.file("m.csg") + " " + dir.file("o.FCStd") +
                                         " --verify --freecadcmd " + fake + " 2>" + dir.file("err.txt") + " <&- >&-'",
                                     &out);
    EXPECT_EQ(rc, 2) << out;
    const std::string err = test::read_file(dir.file("err.txt"));
    EXPECT_NE(err.find("out-line"), std::string::npos) << err;
    EXPECT_NE(err.find("err-line"), std::string::npos) << err;
}

TEST(ChildProcess, ProgramsThatCannotRunAreNamedNotFound) {
    test::TempDir dir;
    ChildProcess c;
    c.argv = {dir.file("missing")};
    EXPECT_EQ(run_child(c).outcome, ChildResult::Outcome::NotFound);
    test::write_file(dir.file("plain"), "not a program\n");
    c.argv = {dir.file("plain")};
    EXPECT_EQ(run_child(c).outcome, ChildResult::Outcome::NotFound);
    c.argv = {"csgray-no-such-program-on-path"};
    EXPECT_EQ(run_child(c).outcome, ChildResult::Outcome::NotFound);
    // A program that runs and chooses 127 is not mistaken for one that could not start.
    c.argv = {write_script(dir, "e127.sh", "exit 127\n")};
    ChildResult r = run_child(c);
    EXPECT_EQ(r.outcome, ChildResult::Outcome::Exited);
    EXPECT_EQ(r.exit_code, 127);
    // Found on PATH, as before.
    c.argv = {"sh", "-c", "exit 3"};
    r = run_child(c);
    EXPECT_EQ(r.outcome, ChildResult::Outcome::Exited);
    EXPECT_EQ(r.exit_code, 3);
}

// A fork without exec (the BRep worker) through enter_own_group / adopt_child_group: its own
// group, registered, so a stop's sweep kills it; the signal mask csgray blocks is reset.
TEST(ChildProcess, AForkedWorkerGetsTheSameGuarantees) {
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) {
        if (!enter_own_group(parent)) _exit(2);
        sigset_t now;
        sigprocmask(SIG_SETMASK, nullptr, &now);
        if (sigismember(&now, SIGTERM)) _exit(3);
        for (;;) pause();
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    ASSERT_GT(pid, 0);
    adopt_child_group(pid);
    EXPECT_EQ(test::process_group(pid), pid);
    EXPECT_EQ(cleanup::registered_count(), 1u);
    cleanup::run_all();  // what a stop by a signal does
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    EXPECT_EQ(cleanup::registered_count(), 0u);
}

TEST(CleanupRegistry, RunAllKillsGroupsAndRemovesFilesAndFolders) {
    test::TempDir dir;
    test::write_file(dir.file("a.tmp-x"), "partial");
    std::filesystem::create_directories(dir.file("scratch/sub"));
    test::write_file(dir.file("scratch/sub/f"), "x");
    test::write_file(dir.file("kept"), "x");
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        execl("/bin/sleep", "sleep", "30", (char*)nullptr);
        _exit(127);
    }
    ASSERT_GT(pid, 0);
    setpgid(pid, pid);
    cleanup::add_file(dir.file("a.tmp-x"));
    cleanup::add_folder(dir.file("scratch"));
    cleanup::add_child_group(pid);
    cleanup::run_all();
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.tmp-x")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("scratch")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("kept")));
    EXPECT_EQ(cleanup::registered_count(), 0u);
}

}  // namespace
}  // namespace csgray
