// The triangles OpenSCAD 2021.01 makes of one polygon face of a polyhedron() (its STL export and
// CGAL render both go through PolysetUtils::tessellate_faces -> GeometryUtils::
// tessellatePolygonWithHoles -> its bundled libtess2 with TESS_CONSTRAINED_DELAUNAY_TRIANGLES and
// no normal given). On a planar convex face any triangulation covers the same points; on a face
// that is not planar the diagonals are the surface, so they must be OpenSCAD's, and a fan of a
// face that is not convex covers points outside it.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace csgray::geometry {

// libtess2's steps, reproduced for one contour: the vertices as floats (OpenSCAD's Vector3f); the
// normal of ComputeNormal; the projection onto the coordinate plane across its longest axis,
// turned so the contour runs counter-clockwise (CheckOrientation); a first triangulation (a
// convex quad: libtess2's monotone sweep, which joins the two vertices that are neither first
// nor last in (s, t) order; any other face: ear clipping); then libtess2's Delaunay edge flips,
// which flip an inner edge when the two angles facing it sum to pi + 0.01 or more. Every
// triangle keeps the face's winding. A face whose projection cannot be ear-clipped (it crosses
// itself) is fanned from its first corner. A face of more than 64 corners (a long cap outline,
// planar in practice, where any covering is right) is filled by GLU's sweep in the same
// projection instead, in O(n log n): ear clipping and the flips would be cubic in it.
// What is proven equal to OpenSCAD's triangles: non-planar quads (convex and nearly rectangular,
// against openscad's STL). A non-convex or longer non-planar face gets ear clipping and the
// flips, which land on libtess2's triangles where the constrained Delaunay triangulation is
// unique; within the flips' slack of a tie they may pick the other diagonal. Every such face is
// still covered exactly once (FaceTriangulation.NonConvexFaceIsCoveredOnce).
void triangulate_face_openscad(const std::vector<Vec3>& vertices, const uint32_t* corners, size_t count,
                               std::vector<std::array<uint32_t, 3>>& out);

}  // namespace csgray::geometry
