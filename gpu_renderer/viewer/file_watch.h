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
    // True once per change, at most every `interval` (a stat per frame would be wasted work).
    bool changed(std::chrono::milliseconds interval = std::chrono::milliseconds(250));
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
    std::chrono::steady_clock::time_point next_check_;
};

}  // namespace csgray::viewer
