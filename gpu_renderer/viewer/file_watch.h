// Notices when a model file changes on disk (modification time or size), polled from the
// viewer's loop: portable, needs no inotify, and an editor's save-by-rename is seen as well.
#pragma once
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

namespace csgray::viewer {

class FileWatch {
public:
    explicit FileWatch(std::string path);
    // True once per change, at most every `interval` (a stat per frame would be wasted work),
    // and only once the change has settled: the same size and modification time on two polls at
    // least `settle` apart. A file still being written (a slow export, `cp` of a large model)
    // keeps changing, and a reload in the middle would read half a model.
    bool changed(std::chrono::milliseconds interval = std::chrono::milliseconds(250),
                 std::chrono::milliseconds settle = std::chrono::milliseconds(200));
    // The file's modification time at the last change seen, on the system clock: a reload
    // measures from the user's save, not from when the change was noticed.
    std::chrono::system_clock::time_point saved_at() const;

private:
    struct Stamp {
        std::filesystem::file_time_type time{};
        uintmax_t size = 0;
        bool exists = false;
        bool operator==(const Stamp&) const = default;
    };
    Stamp stat() const;
    std::string path_;
    Stamp last_;
    Stamp pending_;  // a change seen but not yet settled
    bool has_pending_ = false;
    std::chrono::steady_clock::time_point pending_since_;
    std::chrono::steady_clock::time_point next_check_;
};

}  // namespace csgray::viewer
