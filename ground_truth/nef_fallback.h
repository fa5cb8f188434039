// CGAL's Nef polyhedra for the booleans corefinement refuses: corefinement needs every result
// to be a 2-manifold, so the union of two solids touching along an edge (example022's
// neighbouring cylinders) is declined, though a later union usually covers the edge again.
// OpenSCAD 2021.01 does every boolean with Nef polyhedra, which hold any such solid; here only
// the refused booleans do, and the solid goes back to a mesh as soon as it is a 2-manifold again.
// Its own translation unit: Nef_polyhedron_3 costs minutes and gigabytes to compile.
#pragma once
#include <memory>

#include "core/tree.h"
#include "ground_truth/cgal_mesh.h"

namespace csgray::ground_truth::cgal {

struct NefSolid;  // a Nef polyhedron, plus the leaf of each supporting plane it came from
struct NefDeleter {
    void operator()(NefSolid* s) const;
};
using NefPtr = std::unique_ptr<NefSolid, NefDeleter>;

// A closed triangle mesh (its faces' leaf ids remembered by supporting plane).
NefPtr nef_from_mesh(const Mesh& mesh);
// a = a (op) b.
void nef_combine(NefSolid& a, NefSolid&& b, NodeKind op);
// a = M(a), exactly.
void nef_transform(NefSolid& a, const Affine& m);
bool nef_empty(const NefSolid& a);
size_t nef_face_count(const NefSolid& a);
// When the solid is a 2-manifold again (Nef's is_simple()): its triangulated surface with a leaf
// id per face (that of the input face on the same plane), and true; else false, `out` unchanged.
bool nef_to_mesh(const NefSolid& a, Mesh& out);
void nef_corners(const NefSolid& a, std::vector<Vec3>& out);

}  // namespace csgray::ground_truth::cgal
