// The paper's optimizer pipeline: positive form -> treelet SAH -> height minimisation ->
// general form -> bounds -> flat layout.
#pragma once
#include <cstdint>
#include <string>

#include "core/flat_scene.h"
#include "core/flatten.h"
#include "core/tree.h"

namespace csgray::optimizer {

struct OptimizeReport {
    uint32_t height_before = 0, height_after = 0;
    uint64_t nodes_before = 0, nodes_after = 0;
    double sah_before = 0, sah_after = 0;
    uint64_t rotations = 0;        // all height-lowering rotations
    uint64_t rotations_type2 = 0;  // of them, across two operations (optimizer/height.h)
    double seconds = 0;
    // The optimized tree could not be used and the scene is the unoptimized one (binarized and
    // laid out as flatten() would); `why` says what went wrong.
    bool fell_back = false;
    std::string why;
};

struct OptimizeOptions {
    bool type2_rotations = true;  // off: only the associative (type 1) rotations, for comparison
};

// An equivalent, spatially coherent, shallower scene. Same primitives (ids and provenance).
// With options.root_operands_as_objects every operand of the root union is optimized as its own
// object and stays one subtree (FlatScene::objects), with the SAH over the objects on top.
FlatScene optimize(const Tree& tree, OptimizeReport* report = nullptr, const FlattenOptions& options = {},
                   const OptimizeOptions& optimize_options = {});

// Expected node-box tests per random ray that hits the root box: the sum of every node's box
// area over the root's (surface area heuristic), a size-independent measure of tree quality.
double sah_cost(const FlatScene& scene);

}  // namespace csgray::optimizer
