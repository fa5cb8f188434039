// One statement of a .csg export with its whole body as a flat tree, for evaluating it inside
// csgray (subtree_eval.h): what the streaming builder hands over when it meets a node that is
// not plain CSG (hull, linear_extrude, a 2D shape, ...). Flat and index-linked, so a deep body
// is built, walked and freed without recursion.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "importers/openscad/csg_parser.h"

namespace csgray::openscad {

struct SubtreeNode {
    Statement statement;             // views the parsed text, which must outlive the Subtree
    std::vector<uint32_t> children;  // indices into Subtree::nodes, in file order
};

// nodes[0] is the statement itself; every child has a larger index than its parent, so walking
// the indices downwards visits children before parents. Statements marked `*` or `%` are left
// out with their bodies: OpenSCAD never makes them part of the geometry.
struct Subtree {
    std::vector<SubtreeNode> nodes;
};

// Parses `text` (exactly one statement with its body). Node count and nesting are checked
// against `limits`, locations name `file`.
Status parse_subtree(std::string_view text, const std::string& file, int max_value_depth, const Limits& limits,
                     Subtree& out);

// Whether a subtree makes 2D geometry, 3D geometry or cannot be told without evaluating it,
// read from node names alone (OpenSCAD's rule: an operation has the dimension of its first
// child that has one). This is what lets a 2D-only model be refused before anything is meshed.
enum class Dimension { Unknown, Two, Three };
Dimension subtree_dimension(const Subtree& tree);

}  // namespace csgray::openscad
