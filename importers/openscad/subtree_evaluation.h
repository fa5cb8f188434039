// Every subtree of a .csg export that is not plain CSG, evaluated before the tree is built: in
// csgray (subtree_eval.h) where it can, by openscad otherwise, all of them in parallel over the
// cores, each distinct one once per process (cached by its text and the files it reads). A model
// whose objects are all 2D is refused here, before anything is meshed.
#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/status.h"
#include "importers/openscad/openscad_program.h"
#include "importers/openscad/subtree.h"

namespace csgray::openscad {

struct SubtreeEvaluationOptions {
    Limits limits;  // parse_csg sets the file's own
    std::string base_dir;   // import() and surface() paths are relative to it (the .scad's or .csg's folder)
    std::string scad_path;  // the .scad the export came from, whose lines 2D warnings name; empty for a .csg
    // Subtrees csgray cannot evaluate go to this openscad when set; otherwise they are errors.
    bool openscad_fallback = false;
    OpenScadProgram openscad;
    unsigned threads = 0;  // 0: one per core
    MeshBoolean mesh_boolean;  // 3D booleans below a hull, resize, projection...; unset: openscad's
    // Results kept between processes (subtree_disk_cache.h); empty: memory only. Whatever took
    // openscad or more than kDiskCacheMinSeconds to evaluate is stored.
    std::string disk_cache_dir;
    // A line on stderr every second once the evaluation has taken over one (a model's text()
    // or minkowski() can take seconds before anything else is said).
    bool progress = false;
};
inline constexpr double kDiskCacheMinSeconds = 0.02;

// How one load's subtrees were evaluated (also printed as a note).
struct SubtreeEvaluationStats {
    size_t in_process = 0;  // evaluated by csgray
    size_t by_openscad = 0;  // one openscad process each
    size_t reused = 0;       // distinct subtrees an earlier load had evaluated (the process's cache)
    size_t openscad_runs = 0;  // openscad processes this load started
    size_t from_disk = 0;      // distinct subtrees read from the disk cache
    size_t two_d = 0;        // 2D beside 3D: ignored, not evaluated
    std::string first_fallback;  // why the first subtree went to openscad
    double seconds = 0;      // wall time of the parallel evaluation
};

struct PendingSubtree {
    std::string_view source;
    SourceLocation where;
};

class SubtreeEvaluation {
public:
    SubtreeEvaluation(SubtreeEvaluationOptions options, std::string display_file, int max_value_depth);
    ~SubtreeEvaluation();
    SubtreeEvaluation(const SubtreeEvaluation&) = delete;
    SubtreeEvaluation& operator=(const SubtreeEvaluation&) = delete;

    // All the model's subtrees, in file order, before its tree is built. `has_3d_primitives`:
    // the tree holds 3D geometry besides them; without it and with every subtree 2D, the model
    // is an error saying so.
    Status prepare(const std::vector<PendingSubtree>& subtrees, bool has_3d_primitives);
    // One subtree's result: prepared, cached or evaluated now. Its warnings go to `warnings`.
    Status evaluate(std::string_view source, const SourceLocation& where, Diagnostics* warnings,
                    EvaluatedSubtree& out);
    const SubtreeEvaluationStats& stats() const { return stats_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    SubtreeEvaluationStats stats_;
};

// Process-wide counts, for tests of the cache: subtrees openscad evaluated, evaluated in
// csgray, and served from the cache.
struct ScadCacheStats {
    size_t evaluated = 0;
    size_t in_process = 0;
    size_t reused = 0;
};
ScadCacheStats scad_cache_stats();

}  // namespace csgray::openscad
