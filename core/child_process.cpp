#include "core/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "core/cleanup_registry.h"

extern char** environ;

namespace csgray {

namespace {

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

bool executable_file(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}

// argv[0] as execvp would find it, looked up here because execvp may allocate and so cannot
// run between fork and exec. Empty when nothing on PATH fits (errno-style reason in `why`).
std::string find_program(const std::string& name, int& why) {
    why = ENOENT;
    if (name.find('/') != std::string::npos) return name;  // exec reports what is wrong with it
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
    size_t start = 0;
    while (start <= dirs.size()) {
        size_t end = dirs.find(':', start);
        if (end == std::string::npos) end = dirs.size();
        std::string dir = dirs.substr(start, end - start);
        std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
        if (executable_file(candidate)) return candidate;
        if (access(candidate.c_str(), F_OK) == 0) why = EACCES;
        start = end + 1;
    }
    return {};
}

// Moved above 0-2 (close-on-exec kept): when csgray runs with a standard stream closed, an fd
// opened here could be 0, 1 or 2 itself, and the child's dup2 onto 0-2 would clobber it.
int lifted(int fd) {
    if (fd < 0 || fd > 2) return fd;
    int high = fcntl(fd, F_DUPFD_CLOEXEC, 3);
    int e = errno;
    ::close(fd);
    errno = e;
    return high;
}

int open_output(const std::string& path) {
    if (path.empty()) return lifted(::open("/dev/null", O_WRONLY | O_CLOEXEC));
    return lifted(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600));
}

// Only async-signal-safe calls from here to exec: the parent may have other threads, and the
// child has a copy of their locks (malloc's included) in whatever state they were.
[[noreturn]] void exec_child(const char* program, char* const* argv, char* const* envp, int in, int out, int err,
                             pid_t parent, int report) {
    if (!enter_own_group(parent)) _exit(127);
    signal(SIGPIPE, SIG_DFL);
    if (dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) {
        int e = errno;
        (void)!write(report, &e, sizeof e);
        _exit(127);
    }
    execve(program, argv, envp);
    int e = errno;
    (void)!write(report, &e, sizeof e);
    _exit(127);
}

struct Fds {
    int fd[5] = {-1, -1, -1, -1, -1};
    ~Fds() {
        for (int f : fd)
            if (f >= 0) ::close(f);
    }
};

}  // namespace

bool enter_own_group(pid_t parent) {
    // Its own process group: a timeout or a stop kills the child and whatever it started, and
    // the terminal's Ctrl-C reaches csgray alone, which then stops the group itself.
    setpgid(0, 0);
    // Dies with csgray, even by kill -9; if csgray is already gone, the parent check catches it.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) return false;
    // csgray blocks SIGINT/SIGTERM/SIGHUP for its signal thread (core/signals.h); the child
    // must not inherit that.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    return true;
}

void adopt_child_group(pid_t child) {
    setpgid(child, child);
    cleanup::add_child_group(child);
}

void kill_child_group(pid_t child) {
    if (child > 1) kill(-child, SIGKILL);
    cleanup::remove_child_group(child);
}

void forget_child_group(pid_t child) { cleanup::remove_child_group(child); }

ChildResult run_child(const ChildProcess& child) {
    ChildResult r;
    if (child.argv.empty() || child.argv[0].empty()) {
        r.outcome = ChildResult::Outcome::NotFound;
        r.error = "no program named";
        return r;
    }
    int why = 0;
    const std::string program = find_program(child.argv[0], why);
    if (program.empty()) {
        r.outcome = ChildResult::Outcome::NotFound;
        r.error = std::strerror(why);
        return r;
    }
    std::vector<char*> args;
    for (const std::string& a : child.argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<std::string> env = child_environment(child.environment);
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);

    // Opened here rather than in the child, so a failure is worded with errno like any other and
    // the child only has to dup2. One descriptor for a shared stdout/stderr keeps the order.
    Fds fds;
    int& in = fds.fd[0];
    int& out = fds.fd[1];
    int& err = fds.fd[2];
    in = lifted(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    out = open_output(child.stdout_path);
    const bool shared = !child.stdout_path.empty() && child.stdout_path == child.stderr_path;
    err = shared ? fcntl(out, F_DUPFD_CLOEXEC, 3) : open_output(child.stderr_path);
    if (in < 0 || out < 0 || err < 0) {
        r.error = std::string("cannot open its output files: ") + std::strerror(errno);
        return r;
    }
    // A close-on-exec pipe: it reads end-of-file once the exec succeeded, or the errno of a
    // failed one (the program missing, not executable, a bad interpreter line).
    int report[2];
    if (pipe2(report, O_CLOEXEC) != 0) {
        r.error = std::strerror(errno);
        return r;
    }
    fds.fd[3] = report[0] = lifted(report[0]);
    fds.fd[4] = report[1] = lifted(report[1]);
    if (report[0] < 0 || report[1] < 0) {
        r.error = std::strerror(errno);
        return r;
    }

    const auto start = std::chrono::steady_clock::now();
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
        r.error = std::strerror(errno);
        return r;
    }
    if (pid == 0) exec_child(program.c_str(), args.data(), envp.data(), in, out, err, parent, report[1]);
    adopt_child_group(pid);
    ::close(report[1]);
    fds.fd[4] = -1;
    int exec_errno = 0;
    ssize_t got;
    while ((got = ::read(report[0], &exec_errno, sizeof exec_errno)) < 0 && errno == EINTR) {
    }
    if (got == ssize_t(sizeof exec_errno)) {
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        forget_child_group(pid);
        r.outcome = exec_errno == ENOENT || exec_errno == EACCES || exec_errno == ENOTDIR || exec_errno == ENOEXEC
                        ? ChildResult::Outcome::NotFound
                        : ChildResult::Outcome::SpawnFailed;
        r.error = std::strerror(exec_errno);
        return r;
    }

    const auto deadline = start + std::chrono::seconds(child.timeout_seconds);
    bool timed_out = false, lost = false;
    while (true) {
        // WNOWAIT: the child stays a zombie, so its pid (the group's id) cannot be reused while
        // the rest of its group is killed below.
        siginfo_t info{};
        int w = waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT);
        if (w == 0 && info.si_pid == pid) break;
        if (w < 0 && errno != EINTR) {
            r.error = std::strerror(errno);
            lost = true;
            break;
        }
        if (std::chrono::steady_clock::now() >= deadline) {
            timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    // The whole group, on a timeout and after a normal exit alike: nothing the child started
    // outlives the call (a daemon that left the group with setsid is beyond reach).
    kill_child_group(pid);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (lost) {
        r.outcome = ChildResult::Outcome::SpawnFailed;
    } else if (timed_out) {
        r.outcome = ChildResult::Outcome::TimedOut;
    } else if (WIFEXITED(status)) {
        r.exit_code = WEXITSTATUS(status);
        r.outcome = ChildResult::Outcome::Exited;
    } else {
        r.outcome = ChildResult::Outcome::Killed;
    }
    return r;
}

}  // namespace csgray
