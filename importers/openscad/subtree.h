// One statement of a .csg export with its whole body as a flat tree, for evaluating it inside
// csgray (subtree_eval.h): what the streaming builder hands over when it meets a node that is
// not plain CSG (hull, linear_extrude, a 2D shape, ...). Flat and index-linked, so a deep body
// is built, walked and freed without recursion.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"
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

// Parses `text` (exactly one statement with its body) that starts at `origin` in `file`, which
// every location names. Node count and nesting are checked against `limits`.
Status parse_subtree(std::string_view text, const std::string& file, TextOrigin origin, int max_value_depth,
                     const Limits& limits, Subtree& out);

// Whether a subtree makes 2D geometry, 3D geometry or cannot be told without evaluating it,
// read from node names alone (OpenSCAD's rule: an operation has the dimension of its first
// child that has one). This is what lets a 2D-only model be refused before anything is meshed.
enum class Dimension { Unknown, Two, Three };
Dimension subtree_dimension(const Subtree& tree);

// What a subtree makes, as the streaming builder takes it.
struct EvaluatedSubtree {
    enum class Kind { Empty, TwoD, Solid };
    Kind kind = Kind::Empty;
    // Solid: closed, outward meshes in the statement's parent frame whose union is the geometry
    // (a Minkowski sum of non-convex children is a union of hulls; csgray traces the union as CSG
    // instead of computing it). Each may be convex (hull, minkowski) or not.
    std::vector<TriangleMesh> parts;
};

// Booleans of closed meshes (ground_truth's CGAL corefinement, handed in by the pipeline): what a
// 3D difference or intersection below a mesh-making node needs. `children[i]` is the union of its
// parts; the result is closed and outward, or empty.
using MeshBoolean =
    std::function<Status(NodeKind op, const std::vector<std::vector<TriangleMesh>>& children, TriangleMesh& out)>;

// How the .csg builder turns such a subtree into geometry: `source` is the statement with its body
// exactly as in the .csg text, `where` its location (subtree_evaluation.h is csgray's).
using SubtreeEvaluator =
    std::function<Status(std::string_view source, const SourceLocation& where, EvaluatedSubtree& out)>;

}  // namespace csgray::openscad
