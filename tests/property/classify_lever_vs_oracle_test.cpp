// The classification lever (docs/traversal.md, "Classifying instead of tracing") against the
// all-intersections oracle, on trees made of heavy overlap: a base minus, intersected with, or
// united with balanced unions of dozens of cutters whose volumes add up to more than the base's,
// some of them flush with the base's faces (exactly, as axis-aligned boxes under dyadic
// translations, and to a few ulps, as a computed offset), others rotated and scaled. The lever
// decides by point membership where tracing would find the second operand's first hit; where a
// boundary lies within the flush window it must fall back, so the oracle's flush clustering
// judges every ray. Fixed seeds; a failure prints the seed, the ray and the tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/flatten.h"
#include "core/kernel.h"
#include "optimizer/optimize.h"
#include "oracle/oracle_renderer.h"
#include "property/lever_vs_oracle.h"
#include "property/overlap_trees.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using namespace test::overlap;

void run(bool optimized, bool random_tmin) {
    test::LeverCase c;
    c.trees = test::property_cases(150);
    c.optimized = optimized;
    c.random_tmin = random_tmin;
    test::expect_lever_matches_oracle(c, overlap_tree,
                                      [](uint64_t seed, const Box& b) { return rays_for(seed * 7919 + 3, b, 200); });
}

TEST(ClassifyLever, MatchesOracleOnHeavyOverlap) { run(false, false); }

TEST(ClassifyLever, OptimizedTreesWithRandomTminMatchOracle) { run(true, true); }

}  // namespace
}  // namespace csgray
