#include "core/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace csgray {

namespace {

void redirect(posix_spawn_file_actions_t& actions, int fd, const std::string& path, bool append) {
    if (path.empty()) posix_spawn_file_actions_addopen(&actions, fd, "/dev/null", O_WRONLY, 0);
    else posix_spawn_file_actions_addopen(&actions, fd, path.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0600);
}

// The parent's environment with `extra` set on top, as NAME=value strings.
std::vector<std::string> child_environment(const std::vector<std::pair<std::string, std::string>>& extra) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e) {
        std::string entry = *e;
        bool replaced = false;
        for (const auto& [name, value] : extra) replaced |= entry.compare(0, name.size() + 1, name + "=") == 0;
        if (!replaced) env.push_back(std::move(entry));
    }
    for (const auto& [name, value] : extra) env.push_back(name + "=" + value);
    return env;
}

}  // namespace

ChildResult run_child(const ChildProcess& child) {
    ChildResult r;
    if (child.argv.empty() || child.argv[0].empty()) {
        r.outcome = ChildResult::Outcome::NotFound;
        r.error = "no program named";
        return r;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    const bool shared = !child.stdout_path.empty() && child.stdout_path == child.stderr_path;
    redirect(actions, 1, child.stdout_path, shared);
    redirect(actions, 2, child.stderr_path, shared);
    std::vector<char*> args;
    for (const std::string& a : child.argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<std::string> env = child_environment(child.environment);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    // posix_spawnp: a fork-free start (vfork semantics), safe from a process with threads.
    int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        r.outcome = rc == ENOENT || rc == EACCES || rc == ENOTDIR ? ChildResult::Outcome::NotFound
                                                                 : ChildResult::Outcome::SpawnFailed;
        r.error = std::strerror(rc);
        return r;
    }
    const auto deadline = start + std::chrono::seconds(child.timeout_seconds);
    int status = 0;
    bool timed_out = false;
    while (true) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid) break;
        if (w < 0 && errno != EINTR) {
            r.error = std::strerror(errno);
            return r;
        }
        if (std::chrono::steady_clock::now() >= deadline) {
            kill(pid, SIGKILL);
            while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timed_out) {
        r.outcome = ChildResult::Outcome::TimedOut;
    } else if (WIFEXITED(status)) {
        r.exit_code = WEXITSTATUS(status);
        r.outcome = ChildResult::Outcome::Exited;
        // glibc's posix_spawnp may report a failed exec only as the child's status 127, with
        // nothing written: a program that ran and chose 127 would normally say why.
        struct stat err {};
        bool silent = child.stderr_path.empty() || stat(child.stderr_path.c_str(), &err) != 0 || err.st_size == 0;
        if (r.exit_code == 127 && silent) {
            r.outcome = ChildResult::Outcome::NotFound;
            r.error = "it could not be executed";
        }
    } else {
        r.outcome = ChildResult::Outcome::Killed;
    }
    return r;
}

}  // namespace csgray
