// The import tests' check that a model loads with no openscad run beyond the .scad's export: every
// subtree evaluated in csgray (`in_process` of them, where the test knows how many; -1: any).
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "core/tree.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/scad_runner.h"

namespace csgray::openscad::test_support {

// A .csg (no openscad at all) or a .scad (one openscad run, its export, not counted here).
inline void expect_loads_in_process(const std::string& path, int in_process = -1) {
    SubtreeEvaluationStats stats;
    Tree t;
    Status st;
    if (path.size() > 4 && path.compare(path.size() - 4, 4, ".csg") == 0) {
        CsgReadOptions options;
        options.subtree_stats = &stats;
        st = read_csg_file(path, t, nullptr, options);
    } else {
        ScadOptions options;
        options.subtree_stats = &stats;
        st = read_scad_file(path, t, nullptr, options);
    }
    ASSERT_TRUE(st.ok) << path << ": " << st.to_string();
    if (in_process >= 0) {
        EXPECT_EQ(stats.in_process, size_t(in_process)) << path;
    }
    EXPECT_EQ(stats.by_openscad, 0u) << path << ": " << stats.first_fallback;
    EXPECT_EQ(stats.openscad_runs, 0u) << path;
}

}  // namespace csgray::openscad::test_support
