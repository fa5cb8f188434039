// Whether optimizing pays for itself within one frame (`csgray render`, issue 22): the optimizer
// costs about 1.5-2 us per primitive on the CPU, and on a tree that is already shallow it saves
// about 40-90 ns per pixel of CPU tracing (bench/README: City, Satellites), so there it pays only
// while primitives < pixels / 25. A tree as written with a deep operand (an n-ary difference of
// thousands of holes binarises into a chain thousands high) is traced many times slower than
// optimized whatever the frame size: optimized always. Measured on the nine paper scenes in
// bench/README.md ("One-shot rule").
#pragma once
#include <cstdint>
#include <string>

#include "core/tree.h"

namespace csgray::optimizer {

// Binary heights above which an operand of the root union counts as deep; the paper scenes as
// written have 15-24 (City) or at most 12 per satellite, Cheese 1001-32001.
inline constexpr uint32_t kDeepOperandHeight = 48;
inline constexpr uint64_t kPixelsPerPrimitive = 25;

struct OneShotDecision {
    bool optimize = true;
    uint32_t deepest_operand = 0;  // binary height of the root union's deepest operand, as written
    std::string why;               // one line for --stats
};

// The CPU tracer registers the root union's operands separately (cpu_reference/), so only their
// heights matter; `pixels` is the frame's.
OneShotDecision decide_one_shot(const Tree& tree, uint64_t pixels);

}  // namespace csgray::optimizer
