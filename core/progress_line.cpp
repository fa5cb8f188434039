#include "core/progress_line.h"

#include <chrono>
#include <cstdarg>
#include <cstdio>

namespace csgray {

ProgressLine::ProgressLine(bool on, std::function<std::string(double seconds)> text) : text_(std::move(text)) {
    if (on && text_) thread_ = std::thread([this] { run(); });
}

void ProgressLine::stop() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void ProgressLine::run() {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    while (!cv_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; })) {
        const std::string line = text_(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        // One write per line, so that lines of other threads do not cut into it.
        if (!line.empty()) std::fprintf(stderr, "%s\n", line.c_str());
    }
}

std::string progress_estimate(double seconds, uint64_t done, uint64_t total) {
    if (done == 0 || done >= total) return "";
    return format_text(", about %.0f s left", seconds / double(done) * double(total - done));
}

std::string format_text(const char* format, ...) {
    va_list args;
    va_start(args, format);
    va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string out;
    if (n > 0) {
        out.resize(size_t(n) + 1);
        std::vsnprintf(out.data(), out.size(), format, again);
        out.resize(size_t(n));
    }
    va_end(again);
    return out;
}

}  // namespace csgray
