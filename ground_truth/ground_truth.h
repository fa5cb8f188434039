// A csgray::Tree evaluated into one closed triangle mesh by CGAL's exact corefinement booleans:
// the reference the ray tracers are compared against (docs/ground_truth.md). This header does
// not include CGAL, so the CLI and the tests that use it compile quickly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"
#include "ground_truth/tessellate.h"

namespace csgray::ground_truth {

// The shortcuts of the evaluation (docs/ground_truth.md, "Speed"); on by default (but flatten_unions), each can be
// turned off to measure it or to test that it changes nothing.
struct Levers {
    bool round_between = true;       // corners rounded to doubles after each boolean when still valid
    bool separate = true;            // operands apart by a plane: appended / skipped, not corefined
    bool spread_differences = true;  // a - (b + c) evaluated as a - b - c
    bool common_frame = true;        // a subtree whose leaves share a rotation evaluated in its frame
    // A union's union operands give their operands to it, so the separation sorts them all at
    // once. Off by default: it spares example022 its Nef booleans (the cubes come before the
    // touching cylinders) but merges each cylinder into the large union, 2.4 s against 0.7 s
    // with the small unions and the Nef fallback.
    bool flatten_unions = false;
};

struct EvaluateOptions {
    Tessellation mode = Tessellation::Smooth;
    // Smooth: the chord error; 0 means chord_fraction times the model's bounding-box diagonal.
    double chord_error = 0;
    double chord_fraction = 1e-3;
    double fn = 0, fa = 12, fs = 2;  // Faceted: OpenSCAD's $fn, $fa, $fs for curved leaves
    bool use_cache = true;
    std::string cache_dir;  // empty: default_cache_dir()
    bool progress = false;  // a line on stderr about every second while booleans run
    Limits limits;          // --max-triangles for the faceted leaves
    Levers levers;          // $CSGRAY_CGAL_LEVERS overrides (none, or a list of round,separate,spread,frame,flatten)
};

struct EvaluatedMesh {
    TriangleMesh mesh;               // closed, outward, world space; exactly free of self-intersections
                                     // before rounding to doubles (see warnings)
    std::vector<int32_t> face_leaf;  // per triangle: Primitive::input_index of the leaf it lies on
    double volume = 0;               // of `mesh`, summed in double-double (mesh_volume.h)
    double chord_error = 0;          // the tessellation tolerance actually used (world units)
    Diagnostics warnings;            // e.g. faces that touch after rounding, leaves repaired; cached
                                     // with their leaves' input indices, located again on a read
    bool from_cache = false;
    std::string cache_file;  // where the result was read or written; empty without a cache
};

// Evaluates bottom-up without recursion (n-ary operations folded left to right, as OpenSCAD
// does). A boolean whose result corefinement refuses (not a 2-manifold: operands touching along
// an edge) is done with CGAL's Nef polyhedra instead, with a warning naming the operand. A broken
// polyhedron/import leaf gets what OpenSCAD 2021.01's render gives it, with a warning naming it:
// triangles that would make it non-manifold skipped, and left out if still open inside a boolean
// (docs/ground_truth.md, "Meshes OpenSCAD accepts"). Errors name the leaf involved: a
// self-intersecting leaf mesh, an open one that is the whole model, or a final result that is not
// a 2-manifold.
Status evaluate(const Tree& tree, const EvaluateOptions& options, EvaluatedMesh& out);

// For the rest of the process, evaluate() neither reads nor writes the cache whatever
// EvaluateOptions::use_cache says: the CLI's --no-cache.
void disable_mesh_cache();

// $CSGRAY_CACHE_DIR, else $XDG_CACHE_HOME/csgray, else ~/.cache/csgray.
std::string default_cache_dir();

// Hex digest of everything that decides the evaluated mesh: the reachable tree's structure,
// leaves, shapes and input indices (not colours or locations) and the tessellation settings.
std::string evaluation_key(const Tree& tree, const EvaluateOptions& options, double chord_error);

}  // namespace csgray::ground_truth
