// Leaves of a csgray::Tree as closed triangle meshes in world space, the input of the CGAL
// evaluation: flat leaves exactly, curved leaves either as OpenSCAD 2021.01 facets them or to a
// stated chord error.
#pragma once
#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::ground_truth {

enum class Tessellation {
    Faceted,  // spheres, cones, tori as OpenSCAD 2021.01 tessellates them from $fn, $fa, $fs
    Smooth,   // spheres, cones, tori inscribed with every point of the surface within chord_error
};

struct TessellationOptions {
    Tessellation mode = Tessellation::Smooth;
    double chord_error = 1e-3;      // Smooth: world-space distance bound, > 0
    double fn = 0, fa = 12, fs = 2;  // Faceted: OpenSCAD's special variables (its defaults)
    Limits limits;                   // --max-triangles, checked before a facet is made
};

// Faceted mode for a tree read without it (.json, .csgb, generated): every Sphere and Cone leaf
// becomes the ConvexPolyhedron the .csg importer's --fidelity faceted code makes from the same
// sphere()/cylinder() call (both call geometry/openscad_facets.h), and every Torus a Mesh in the
// manner of rotate_extrude(circle()).
// OpenSCAD's r is read from the leaf's transform as its largest stretch (exact when the
// transforms above the primitive are rigid). The CSG tracers and the CGAL mesh of the result
// describe the same solid.
Status facet_tree(const Tree& in, const TessellationOptions& options, Tree& out);

// One leaf, closed, in world space (orientation may be inward for mirroring transforms; the
// evaluator turns it). Faceted mode facets Sphere, Cone and Torus as facet_tree does.
Status tessellate_leaf(const Tree& tree, const Primitive& leaf, const TessellationOptions& options, TriangleMesh& out);

}  // namespace csgray::ground_truth
