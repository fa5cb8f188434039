// OpenSCAD 2021.01's hull() of 3D children (CGALUtils::applyHull): the convex hull of every
// vertex of every child, computed here with qhull instead of CGAL's convex_hull_3. It exists once
// so that hull() and minkowski() (the hull of pairwise vertex sums) share the same hull and the
// same rules for degenerate input.
#pragma once
#include <vector>

#include "core/math.h"
#include "core/status.h"
#include "core/tree.h"

namespace csgray::geometry {

// The convex hull of `points` as a closed triangle mesh, counter-clockwise seen from outside,
// whose vertices are exactly the hull's extreme points (points inside, on a face or on an edge
// are left out, duplicates count once). Coplanar faces come back as several triangles.
//
// Degenerate input gives an empty mesh and success, as OpenSCAD's hull gives an empty object:
// 3 points or fewer (OpenSCAD counts them with their duplicates), or points that are all
// coincident, collinear or coplanar (checked with the real openscad: hull() of flat cubes is
// "empty"). A non-finite coordinate is an error (OpenSCAD never produces one), as is any other
// failure qhull reports; qhull never prints and never exits the process: its messages become the
// Status's text. Thread-safe: every call has its own qhull state.
Status hull_3d(const std::vector<Vec3>& points, TriangleMesh& out);

// Whether `mesh` bounds one convex solid: closed and consistently oriented, connected, of
// positive volume, and no edge folds inward (the far corner of each edge's second triangle lies
// on or behind the first triangle's plane, within 1e-9 of the mesh's size). A hull_3d result is.
bool is_convex(const TriangleMesh& mesh);

}  // namespace csgray::geometry
