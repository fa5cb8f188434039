// Reading OpenSCAD 2021.01 `.csg` exports (and hand-written files in the same subset) into
// csgray's tree, with OpenSCAD's own meaning of empty children, modifiers and colours.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/overlay_tree.h"
#include "core/tree.h"
#include "importers/openscad/subtree_evaluation.h"

namespace csgray::openscad {

// How sphere() and cylinder() become leaves. Smooth: the exact ball / cone. Faceted: the convex
// polyhedron OpenSCAD 2021.01 itself would tessellate from $fn/$fa/$fs, so renders match
// openscad's own meshes (an STL export). Cubes and polyhedra are the same either way.
enum class Fidelity { Smooth, Faceted };

// The fidelity rule's exception: OpenSCAD users write a small `$fn` when they want the polygon
// (a hex nut is cylinder($fn = 6), a pyramid cylinder(r1 = 1, r2 = 0, $fn = 4)), so a sphere,
// cylinder, circle or rotate_extrude whose own $fn is at most this is drawn as OpenSCAD's facets
// in the smooth fidelity too. Larger $fn, and fragment counts from $fa/$fs ($fn = 0), stay exact
// quadrics: there the facets only approximate a round shape.
inline constexpr double kPolygonMaxFn = 8;
// True for 0 < fn <= kPolygonMaxFn ($fn below 3 still makes OpenSCAD's 3 fragments).
inline bool is_explicit_polygon(double fn) { return fn > 0 && fn <= kPolygonMaxFn; }

// "smooth" / "faceted"; false for anything else.
bool parse_fidelity(std::string_view text, Fidelity& out);
// The name parse_fidelity reads back.
const char* fidelity_name(Fidelity fidelity);

struct CsgReadOptions {
    // The input's size (--max-file-bytes), node count (--max-nodes), nesting (--max-depth) and
    // faceted tessellations (--max-triangles) are checked against these.
    Limits limits;
    int max_value_depth = 64;  // nesting of [ ] in one argument; values are parsed recursively
    // Subtrees that are not plain CSG (hull, minkowski, extrusions, 2D shapes, text, import, ...)
    // are evaluated before the tree is built (subtree_evaluation.h): in csgray, by openscad where
    // subtrees.openscad_fallback allows. False: they are errors ("'hull' is not supported").
    bool evaluate_subtrees = true;
    SubtreeEvaluationOptions subtrees;
    // How this load's subtrees were evaluated, when given.
    SubtreeEvaluationStats* subtree_stats = nullptr;
    Fidelity fidelity = Fidelity::Smooth;
    // Receives the `#` and `%` subtrees (csg_builder.h) when given; null: `%` is skipped, `#` ignored.
    std::vector<OverlayTree>* overlays = nullptr;
};

// Parses OpenSCAD .csg text. `display_name` is used in every error/warning location. On error
// the returned Status is located at the offending token (`file:line:col: message`) and `out` is
// unspecified. Warnings are appended to `warnings` when it is given.
Status parse_csg(std::string_view text, const std::string& display_name, Tree& out,
                 Diagnostics* warnings = nullptr, const CsgReadOptions& options = {});

// Reads the file and parses it with the path as display name; a missing, unreadable or too
// large file gives a Status naming the path.
Status read_csg_file(const std::string& path, Tree& out, Diagnostics* warnings = nullptr,
                     const CsgReadOptions& options = {});

}  // namespace csgray::openscad
