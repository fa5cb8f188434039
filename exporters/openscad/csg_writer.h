// csgray::Tree -> OpenSCAD .csg text (also valid .scad) that OpenSCAD 2021.01 and csgray's own
// reader accept: one `multmatrix(...) cube/sphere/cylinder/polyhedron` per primitive (a torus,
// which OpenSCAD lacks, as `rotate_extrude` of a circle), colours kept, a leaf's provenance
// object name (a FreeCAD object's) as a `// name` comment after it, numbers in shortest
// round-trip form, so reading the text back gives the same doubles.
#pragma once
#include <string>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::exporters {

struct CsgWriteOptions {
    // $fn of every sphere and cylinder. Sizes live in the multmatrix, so OpenSCAD's $fa/$fs
    // defaults would see r = 1 and give 5 fragments; csgray itself ignores this.
    int fragments = 24;
    std::string header_comment;  // written as `// ...` lines first, when not empty
};

// Iterative: a tree a million operations deep is written without deep recursion (indentation
// stops growing after 32 levels to keep such a file linear in size). Fails only on a tree that
// breaks the Tree invariant (an index out of range, a node reached twice).
Status write_csg_text(const Tree& tree, std::string& out, const CsgWriteOptions& options = {});

// write_csg_text, then write_file_atomically; errors name `path`.
Status write_csg_file(const std::string& path, const Tree& tree, const CsgWriteOptions& options = {});

}  // namespace csgray::exporters
