#include "gpu_renderer/viewer/file_watch.h"

#include <system_error>

namespace csgray::viewer {

FileWatch::FileWatch(std::string path) : path_(std::move(path)), last_(stat()) {}

FileWatch::Stamp FileWatch::stat() const {
    Stamp s;
    std::error_code ec;  // a file that is briefly missing during a save is not an error
    s.time = std::filesystem::last_write_time(path_, ec);
    if (ec) return s;
    s.size = std::filesystem::file_size(path_, ec);
    s.exists = !ec;
    return s;
}

bool FileWatch::changed(std::chrono::milliseconds interval, std::chrono::milliseconds settle) {
    auto now = std::chrono::steady_clock::now();
    if (now < next_check_) return false;
    next_check_ = now + interval;
    Stamp s = stat();
    if (s == last_ || !s.exists) {
        has_pending_ = false;  // back as it was (or gone for a moment): nothing to reload yet
        return false;
    }
    if (!has_pending_ || !(s == pending_)) {
        pending_ = s;
        has_pending_ = true;
        pending_since_ = now;
        return false;
    }
    if (now - pending_since_ < settle) return false;
    last_ = s;
    has_pending_ = false;
    return true;
}

std::chrono::system_clock::time_point FileWatch::saved_at() const {
    return std::chrono::time_point_cast<std::chrono::system_clock::duration>(
        std::chrono::file_clock::to_sys(last_.time));
}

}  // namespace csgray::viewer
