// The paper's Swiss cheese: a block minus overlapping spherical holes of varying radius, on a
// cheese board. Written as an OpenSCAD user would:
//   union() { board; difference() { block; hole; hole; ...; } }
// one n-ary difference, which binarises into a left-deep chain as long as the hole count: the
// shape the optimizer has to fix. Primitives: holes + 2 (the block and the board).
#pragma once
#include <cstdint>
#include <string>

#include "core/tree.h"

namespace csgray::scenes {

struct CheeseParams {
    uint32_t holes = 1000;
    // Total hole volume over block volume. Holes overlap heavily and stick out of the block;
    // larger variants also remove more (the paper: more overlapped primitives).
    double removed_fraction = 0.9;
    // The board under the block; without it the fitted default view is filled by the block.
    bool board = true;
};

// Variant 'a', 'b' or 'c': 1000, 8000 and 32000 holes (1002, 8002, 32002 primitives).
CheeseParams cheese_params(char variant);

// The dense stress variant (`csgray scene cheese --variant dense`, issue 22): 8,000 holes whose
// volumes add up to twice the block's, no board (the root is the difference itself); a ray
// crosses dozens of overlapping holes. Not one of the paper's scenes.
CheeseParams dense_cheese_params();

Tree generate_cheese(const CheeseParams& params, uint64_t seed, const std::string& label);

}  // namespace csgray::scenes
