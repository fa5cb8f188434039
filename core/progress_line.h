// A line on stderr every second while a long step runs, so that no step is silent however long a
// single call inside it takes (issue 19's 2 s rule): the CGAL booleans (ground_truth/evaluate.cpp),
// the FreeCAD BRep pool (importers/freecad/brep_pool.cpp) and a load's subtree evaluation
// (importers/openscad/subtree_evaluation.cpp). One mechanism for all three: a thread of its own
// writes the line, so the step needs no clock and no wake-ups of its own.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace csgray {

class ProgressLine {
public:
    // text(seconds since the line started) makes each line, without its newline; "" writes none.
    // It runs on the line's own thread, under the lock update() takes. `on` false (stderr is not
    // wanted: the caller's progress option) starts no thread and writes nothing.
    ProgressLine(bool on, std::function<std::string(double seconds)> text);
    // Stops the thread; no line is written after it returns. For a step that prints its own
    // summary: stop first, so that no progress line can follow the summary.
    void stop();
    ~ProgressLine() { stop(); }
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // Runs `change` under the lock text() runs under: for what text() reads that an atomic cannot
    // hold (a name, several values that must agree).
    template <class F>
    void update(F&& change) {
        std::lock_guard<std::mutex> lock(mutex_);
        change();
    }

private:
    void run();

    std::function<std::string(double)> text_;
    std::mutex mutex_;
    std::condition_variable cv_;
    bool stop_ = false;
    std::thread thread_;
};

// ", about N s left" at the rate so far (done of total after `seconds`), or "" while none is done
// or all are: the estimate a line adds where the step knows its total.
std::string progress_estimate(double seconds, uint64_t done, uint64_t total);

// printf into a string, for text().
std::string format_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace csgray
