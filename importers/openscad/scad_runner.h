// Reading OpenSCAD `.scad` programs by running the real openscad once: it exports the program as
// .csg (evaluating the language, which csgray never interprets itself), csg_reader parses it, and
// subtrees that are not plain CSG (hull, minkowski, extrusions, 2D, text, import, ...) are
// evaluated in csgray (subtree_evaluation.h); only those it cannot evaluate go back to openscad,
// in parallel.
#pragma once
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"
#include "importers/openscad/csg_reader.h"
#include "importers/openscad/openscad_program.h"
#include "importers/openscad/subtree_evaluation.h"

namespace csgray::openscad {

struct ScadOptions : OpenScadProgram {
    Fidelity fidelity = Fidelity::Smooth;  // of the exported .csg's spheres and cylinders
    Limits limits;  // for the exported .csg (as CsgReadOptions::limits) and each subtree's STL
    SubtreeEvaluationStats* subtree_stats = nullptr;  // how the subtrees were evaluated, when given
    MeshBoolean mesh_boolean;  // SubtreeEvaluationOptions::mesh_boolean
    std::string disk_cache_dir;  // SubtreeEvaluationOptions::disk_cache_dir
    bool progress = false;       // SubtreeEvaluationOptions::progress
    std::vector<OverlayTree>* overlays = nullptr;  // CsgReadOptions::overlays
};

// Runs `openscad -o TMP.csg path` in a private temporary folder (removed afterwards) and reads
// the result. OpenSCAD's own WARNING/ERROR lines are located at the .scad file and line they name
// (warnings are appended to `warnings` when given; the first ERROR is the returned Status). A missing openscad gives a message saying how to install it.
//
// A 2D object beside 3D ones is ignored with a warning, as OpenSCAD 2021.01 does (it renders
// such a model and warns "Mixing 2D and 3D objects is not supported"); the warning names the
// .scad line of the call when the .scad text has exactly one call of that 2D module (else the
// candidate lines). A model whose objects are all 2D is an error saying so.
//
// Evaluated subtrees are cached in the process by their text and by the size, modification time
// and content hash of every file they read (import(), surface()).
//
// Provenance: the .csg export carries no .scad line numbers (modules and loops are already
// expanded), so primitives cannot be traced back to a .scad line. Their `where` names the .scad
// with the suffix " (exported .csg)" and keeps the line:column in the exported .csg text.
Status read_scad_file(const std::string& path, Tree& out, Diagnostics* warnings = nullptr,
                      const ScadOptions& options = {});

}  // namespace csgray::openscad
