// Golden-style CLI test over OpenSCAD's own example models (exported to .csg by the real
// openscad, bundled in examples/openscad): the same input through every backend, per-pixel
// agreement of depth and primitive ids. The oracle is the judge; no stored images are involved.
// Ids may differ only on coincident faces (OpenSCAD models are full of them: a cube and a
// cylinder with the same top), where two primitives own the same surface and either id is right;
// each such pixel is verified to be one, by the oracle's crossing list for that pixel's ray.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "render_agreement.h"
#include "test_helpers.h"

namespace csgray {
namespace {

namespace fs = std::filesystem;

class ExampleModel : public testing::TestWithParam<std::string> {};

TEST_P(ExampleModel, CpuAndOracleAgreePerPixel) {
    // The oracle judges the tree as written; the tracer runs on the optimized tree (the
    // default), so this also checks the optimizer on real models.
    test::RenderAgreement a;
    ASSERT_NO_FATAL_FAILURE(test::compare_cpu_and_oracle(test::source_path("examples/openscad/" + GetParam() + ".csg"),
                                                         {"120x90", true, false}, a));
    EXPECT_GT(a.hits, 0u);
    EXPECT_EQ(a.depth_mismatch, 0u) << "of " << a.pixels << " pixels";
    EXPECT_EQ(a.id_mismatch, 0u) << "of " << a.pixels << " pixels (" << a.coincident << " on coincident faces)";
    EXPECT_EQ(a.normal_mismatch, 0u) << "of " << a.pixels << " pixels";
    if (a.coincident) std::printf("%zu pixels on coincident faces, where either id is right\n", a.coincident);
}

std::vector<std::string> bundled_examples() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(test::source_path("examples/openscad")))
        if (e.path().extension() == ".csg") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

INSTANTIATE_TEST_SUITE_P(OpenScadExamples, ExampleModel, testing::ValuesIn(bundled_examples()),
                         [](const testing::TestParamInfo<std::string>& info) { return test::parameter_name(info.param); });

}  // namespace
}  // namespace csgray
