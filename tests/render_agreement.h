// Per-pixel agreement of the cpu tracer (on the optimized tree, the default) and the oracle (on
// the tree as written, --no-optimize), both run through the CLI on one model, so the file's
// dispatch and the optimizer are covered too. Ids may differ only on coincident faces, where two
// primitives own the same surface and either id is right; each such pixel is verified to be one
// by the oracle's crossing list for that pixel's ray.
#pragma once
#include <cstddef>
#include <string>

namespace csgray::test {

struct RenderAgreementOptions {
    std::string size;      // WxH
    bool normals = false;  // also render and compare --normals
    bool png = false;      // also write the -o image
};

struct RenderAgreement {
    size_t pixels = 0;
    size_t hits = 0;             // pixels the oracle hits
    size_t depth_mismatch = 0;   // hit/miss differs, or depth beyond 1e-5 relative
    size_t id_mismatch = 0;      // ids differ and not on a coincident face
    size_t coincident = 0;       // ids differ on a coincident face (either id is right)
    size_t normal_mismatch = 0;  // same id, normals apart by more than acos(0.999); only with normals
};

// Renders `model` with both renderers and counts the disagreements into `out`. Uses gtest
// assertions for the renders and their files: call through ASSERT_NO_FATAL_FAILURE.
void compare_cpu_and_oracle(const std::string& model, const RenderAgreementOptions& options, RenderAgreement& out);

}  // namespace csgray::test
