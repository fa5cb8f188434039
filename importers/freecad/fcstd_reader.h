// Reading FreeCAD `.FCStd` documents into csgray's tree, without FreeCAD: Part primitives
// become exact leaves, Part booleans CSG operations, App::Part containers transforms, and every
// other solid (PartDesign bodies, Part::Feature, imported shapes) a mesh tessellated from its
// stored BRep by OpenCASCADE. What is shown follows FreeCAD: visible objects that no visible
// boolean (or other consuming feature) uses, inside visible containers. See
// docs/freecad_importer.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tree.h"
#include "importers/freecad/brep_mesh.h"
#include "importers/freecad/fcstd_archive.h"
#include "importers/freecad/fcstd_document.h"

namespace csgray::freecad {

struct FcstdReadOptions {
    // Checked against these: each zip entry read (--max-zip-entry-bytes) and their sum
    // (--max-zip-total-bytes); the document's objects and the tree's nodes (--max-nodes; objects
    // shared by several booleans are copied per use, so a chain of diamonds could multiply);
    // each tessellated shape's triangles (--max-triangles).
    Limits limits;
    ArchiveLimits archive;    // the zip's bounds that have no flag (entry count, ratio)
    DocumentLimits document;  // Document.xml's nesting
    BrepMeshOptions mesh;
};

// Every leaf's `where` is {path, 0, 0, "Name (Label)"}. Warnings are appended to `warnings`
// when given: stored shapes that disagree with their parameters, shapes without solids, meshes
// that do not close.
Status read_fcstd_file(const std::string& path, Tree& out, Diagnostics* warnings = nullptr,
                       const FcstdReadOptions& options = {});

// The same from an already opened archive (for tests that build archives in memory).
Status read_fcstd(Archive& archive, Tree& out, Diagnostics* warnings, const FcstdReadOptions& options);

}  // namespace csgray::freecad
