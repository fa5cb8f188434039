#include "core/cleanup_registry.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

namespace csgray::cleanup {

namespace {

struct Registry {
    std::mutex lock;
    std::vector<std::string> files, folders;
    std::vector<pid_t> groups;
};

// Never destroyed: a stop may come while static destructors run at exit.
Registry& registry() {
    static Registry* r = new Registry;
    return *r;
}

template <class T>
void erase_one(std::vector<T>& v, const T& x) {
    auto it = std::find(v.begin(), v.end(), x);
    if (it != v.end()) v.erase(it);
}

}  // namespace

void add_file(const std::string& path) {
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    r.files.push_back(path);
}

void remove_file(const std::string& path) {
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    erase_one(r.files, path);
}

void add_folder(const std::string& path) {
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    r.folders.push_back(path);
}

void remove_folder(const std::string& path) {
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    erase_one(r.folders, path);
}

void add_child_group(pid_t pgid) {
    if (pgid <= 1) return;  // kill(-1) or kill(0) would reach far more than one child
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    r.groups.push_back(pgid);
}

void remove_child_group(pid_t pgid) {
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    erase_one(r.groups, pgid);
}

void run_all(int then_exit) {
    Registry& r = registry();
    std::unique_lock<std::mutex> g(r.lock);
    // Children first: a killed openscad no longer writes into the folders removed next.
    for (pid_t pgid : r.groups) kill(-pgid, SIGKILL);
    // SIGKILL takes effect before the child returns to user space, but a system call already
    // under way (its last write into the scratch folder) may still finish: reap what can be
    // reaped, briefly, so the folders below are not refilled after they are emptied.
    if (!r.groups.empty() && then_exit >= 0) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
        for (pid_t pgid : r.groups)
            while (kill(-pgid, 0) == 0 && std::chrono::steady_clock::now() < until)
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    for (const std::string& f : r.files) ::unlink(f.c_str());
    for (const std::string& d : r.folders) {
        std::error_code ec;
        std::filesystem::remove_all(d, ec);
    }
    r.groups.clear();
    r.files.clear();
    r.folders.clear();
    if (then_exit >= 0) _exit(then_exit);
}

size_t registered_count() {
    Registry& r = registry();
    std::lock_guard<std::mutex> g(r.lock);
    return r.files.size() + r.folders.size() + r.groups.size();
}

}  // namespace csgray::cleanup
