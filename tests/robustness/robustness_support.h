// Shared checks of the robustness tests: a command that must fail cleanly (non-zero exit, a
// message, nothing written next to the input), run on the real csgray binary.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "test_helpers.h"

namespace csgray::test {

// Names in `dir` other than `inputs`: output files, or temporaries a failed write left behind.
inline std::set<std::string> stray_files(const TempDir& dir, const std::set<std::string>& inputs) {
    std::set<std::string> stray;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        std::string name = e.path().filename().string();
        if (!inputs.count(name)) stray.insert(name);
    }
    return stray;
}

inline std::string joined(const std::set<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += n + " ";
    return s;
}

// Runs `csgray ARGS` (ARGS may name files in `dir`), expects a non-zero exit, every one of
// `messages` in its output, and no file in `dir` besides `inputs`. Returns the output.
inline std::string expect_clean_failure(const TempDir& dir, const std::string& args, const std::set<std::string>& inputs,
                                        std::initializer_list<std::string> messages, const std::string& env = "") {
    std::string out;
    int rc = run_command(env + (env.empty() ? "" : " ") + csgray_binary() + " " + args, &out);
    // A signal (crash, abort, sanitizer) is not a clean failure: run_command gives -1 for it, or
    // 128 + the signal when a shell was in between; csgray's own errors exit with 2, command-line
    // errors with 3 (cli/exit_codes.h).
    EXPECT_GT(rc, 0) << args << "\n" << out;
    EXPECT_LT(rc, 128) << "not a clean exit: " << args << "\n" << out;
    for (const auto& m : messages) EXPECT_NE(out.find(m), std::string::npos) << "'" << m << "' missing from:\n" << out;
    EXPECT_TRUE(stray_files(dir, inputs).empty()) << "left behind: " << joined(stray_files(dir, inputs));
    return out;
}

}  // namespace csgray::test
