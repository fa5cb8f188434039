// core/progress_line.h: the one progress line of the CGAL booleans, the BRep pool and the subtree
// evaluation. Its estimate is checked against the arithmetic of a steady rate; the line itself by
// what reaches stderr (waiting for the thread's first call, never for a time).
#include "core/progress_line.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace csgray {
namespace {

TEST(ProgressLine, EstimateIsTheRemainderAtTheRateSoFar) {
    // 2 of 6 in 10 s: 4 more at 5 s each.
    EXPECT_EQ(progress_estimate(10, 2, 6), ", about 20 s left");
    EXPECT_EQ(progress_estimate(3, 1, 2), ", about 3 s left");
    // Nothing done yet, or all of it: no rate, or nothing left to estimate.
    EXPECT_EQ(progress_estimate(10, 0, 6), "");
    EXPECT_EQ(progress_estimate(10, 6, 6), "");
    EXPECT_EQ(progress_estimate(10, 7, 6), "");
}

TEST(ProgressLine, FormatTextHoldsLongLines) {
    const std::string name(5000, 'x');
    const std::string s = format_text("%s: %zu/%zu, %.1f s", name.c_str(), size_t(3), size_t(7), 1.25);
    EXPECT_EQ(s, name + ": 3/7, 1.2 s");
    EXPECT_EQ(format_text("%s", ""), "");
}

TEST(ProgressLine, WritesWhatTextSaysOnItsOwnThreadAndNothingOnceGone) {
    std::mutex m;
    std::condition_variable cv;
    int calls = 0;
    double first_seconds = -1;
    std::thread::id caller = std::this_thread::get_id(), writer;
    testing::internal::CaptureStderr();
    {
        ProgressLine line(true, [&](double seconds) {
            std::lock_guard<std::mutex> lock(m);
            if (calls++ == 0) first_seconds = seconds, writer = std::this_thread::get_id();
            cv.notify_all();
            return calls == 1 ? std::string("csgray: test: step 1/2") : std::string();  // "": no line
        });
        int seen = 0;
        line.update([&] { seen = 1; });  // runs here, at once
        EXPECT_EQ(seen, 1);
        std::unique_lock<std::mutex> lock(m);
        ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return calls >= 1; }));
    }
    const int after = calls;
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, "csgray: test: step 1/2\n");
    EXPECT_NE(writer, caller);
    EXPECT_GE(first_seconds, 1.0);  // a second after it started, not at once
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(calls, after);  // the thread is joined
}

TEST(ProgressLine, OffWritesNothing) {
    int calls = 0;
    testing::internal::CaptureStderr();
    {
        ProgressLine line(false, [&](double) {
            ++calls;
            return std::string("csgray: never");
        });
        // Past the first second a line that was on would have been written.
        std::this_thread::sleep_for(std::chrono::milliseconds(1300));
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(calls, 0);
}

// A step that prints its own summary stops the line first (the CGAL summary, the BRep pool's):
// once stop() returns, text() is never called again, however long the owner lives on.
TEST(ProgressLine, StopIsFinalBeforeTheOwnerGoes) {
    std::mutex m;
    std::condition_variable cv;
    int calls = 0;
    testing::internal::CaptureStderr();
    {
        ProgressLine line(true, [&](double) {
            std::lock_guard<std::mutex> lock(m);
            ++calls;
            cv.notify_all();
            return std::string("csgray: test: running");
        });
        {
            std::unique_lock<std::mutex> lock(m);
            ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return calls >= 1; }));
        }
        line.stop();
        const int at_stop = calls;
        std::fprintf(stderr, "csgray: test: summary\n");
        line.stop();  // twice is harmless (the destructor stops again)
        int seen = 0;
        line.update([&] { seen = 1; });  // still runs the change, with no thread
        EXPECT_EQ(seen, 1);
        std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // a line would be due by now
        EXPECT_EQ(calls, at_stop);
    }
    const std::string err = testing::internal::GetCapturedStderr();
    const std::string summary = "csgray: test: summary\n";
    ASSERT_GE(err.size(), summary.size());
    EXPECT_EQ(err.substr(err.size() - summary.size()), summary);  // nothing after the summary
}

}  // namespace
}  // namespace csgray
