// From the stream of statements to a csgray::Tree: OpenSCAD's modifiers, transform and colour
// inheritance, and its rules for empty and absent children.
#pragma once
#include <string_view>

#include <vector>

#include "core/overlay_tree.h"
#include "core/tree.h"
#include "importers/openscad/csg_arguments.h"
#include "importers/openscad/csg_reader.h"

namespace csgray::openscad {

// cube, sphere, cylinder, polyhedron: the primitives the builder reads itself.
bool is_csg_primitive(std::string_view name);
// group, union, intersection, difference, render, color, multmatrix: the operations it reads
// itself; any other statement is a subtree to evaluate.
bool is_csg_operation(std::string_view name);

// Parses `text` and builds `out` (replacing its contents). The tree may hold nodes the root does
// not reach (an intersection emptied by a late child); warnings go to `diag`.
// `evaluate` (may be null or empty) turns unsupported subtrees into mesh leaves.
// `overlays` (may be null: then `%` subtrees are skipped and `#` is ignored) receives, in file
// order, each `#` subtree (also kept in the model) and each `%` subtree (left out of it), each
// a tree of its own in the colours the preview draws it in (core/overlay_tree.h).
Status build_tree(std::string_view text, int max_value_depth, const ReadContext& diag, Tree& out,
                  const SubtreeEvaluator* evaluate = nullptr, bool faceted = false,
                  std::vector<OverlayTree>* overlays = nullptr);

}  // namespace csgray::openscad
