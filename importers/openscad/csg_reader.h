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
#include "core/tree.h"

namespace csgray::openscad {

// Evaluates a subtree csgray has no exact shape for (hull, minkowski, linear_extrude, import,
// ...). `source` is the statement with its body exactly as in the .csg text; `where` is the
// statement's location. On success `mesh` holds the solid in the statement's parent frame (closed,
// outward), or no triangles when the geometry is empty.
using SubtreeEvaluator =
    std::function<Status(std::string_view source, const SourceLocation& where, TriangleMesh& mesh)>;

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
    // Unset: such subtrees are an error ("'hull' is not supported yet"), as for a plain .csg.
    SubtreeEvaluator evaluate_subtree;
    Fidelity fidelity = Fidelity::Smooth;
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
