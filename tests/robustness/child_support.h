// Shared pieces of the child-process and signal tests: fake programs written as shell scripts,
// pid files they leave, and whether a process is still alive.
#pragma once
#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "test_helpers.h"

namespace csgray::test {

// An executable shell script `name` in `dir`.
inline std::string write_script(const TempDir& dir, const std::string& name, const std::string& body) {
    write_file(dir.file(name), "#!/bin/sh\n" + body);
    std::filesystem::permissions(dir.file(name), std::filesystem::perms::owner_all);
    return dir.file(name);
}

// A process that exists and is not a zombie (a zombie has done all it will do; whoever inherited
// it may simply not have reaped it yet).
inline bool alive(pid_t pid) {
    if (pid <= 0 || kill(pid, 0) != 0) return false;
    const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
    size_t close = stat.rfind(')');
    return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

// Polls `done` every 10 ms for up to `seconds`: for events that follow a kill or an exit a
// moment later (not a timing assertion: the bound is only how long a failure takes to show).
inline bool eventually(const std::function<bool()>& done, double seconds = 5) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done()) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

inline pid_t read_pid(const std::string& path) { return pid_t(std::atol(read_file(path).c_str())); }

// The process group of `pid`, from /proc (-1 when it is gone).
inline pid_t process_group(pid_t pid) {
    const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
    size_t close = stat.rfind(')');
    if (close == std::string::npos) return -1;
    // After ") ": state ppid pgrp ...
    int ppid = 0, pgrp = -1;
    char state = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %d %d", &state, &ppid, &pgrp) != 3) return -1;
    return pid_t(pgrp);
}

// A fake program that records its pid and its background child's pid in `tag`.child/.grandchild
// (then `tag`.ready), then sleeps: a stand-in for a slow openscad that started a helper of its
// own, which would outlive it (60 s against 30 s) unless killed with its group.
inline std::string slow_program(const TempDir& dir, const std::string& tag) {
    return write_script(dir, tag + ".sh",
                        "echo $$ > " + dir.file(tag + ".child") + "\nsleep 60 &\necho $! > " + dir.file(tag + ".grandchild") +
                            "\ntouch " + dir.file(tag + ".ready") + "\nsleep 30\n");
}

}  // namespace csgray::test
