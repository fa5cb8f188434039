// The first pass of a .csg load: which subtrees it holds (the statements the builder hands to
// the subtree evaluator), found by a scan that leaves arguments unread, so the subtrees can be
// evaluated all at once, in parallel, before the one full parse builds the tree.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"
#include "importers/openscad/subtree_evaluation.h"

namespace csgray::openscad {

struct SubtreeScan {
    // The outermost subtrees in file order (text and location exactly as the builder passes them).
    // A text with a `!` root modifier is not scanned (scan_subtrees fails): only the builder knows
    // which statements the root leaves out, and those must not be evaluated.
    std::vector<PendingSubtree> subtrees;
    // A primitive statement (or a torus pattern) outside every subtree and every `*`: the model
    // may hold 3D geometry of its own (an over-estimate: a zero-size cube counts).
    bool has_3d_primitives = false;
};

// `faceted`: as for build_tree; in the smooth fidelity a rotate_extrude that is the torus
// pattern (torus_pattern.h) becomes a Torus primitive, no subtree.
Status scan_subtrees(std::string_view text, const std::string& file, int max_value_depth, bool faceted,
                     SubtreeScan& out);

}  // namespace csgray::openscad
