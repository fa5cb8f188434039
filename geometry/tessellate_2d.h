// Triangles filling a 2D polygon with holes: the caps of linear_extrude and of a partial
// rotate_extrude. OpenSCAD 2021.01 triangulates a Polygon2d with CGAL's constrained Delaunay
// triangulation, keeping the faces of odd nesting depth (Polygon2d::tessellate in
// Polygon2d-CGAL.cc); the same region is filled here by GLU's tessellator (SGI's sweep, the
// algorithm of OpenSCAD's bundled libtess2) with the odd winding rule. Both use the outline
// points and add none where outlines do not cross, so the caps have OpenSCAD's vertices and
// area; the diagonals chosen may differ.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/status.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

struct Triangles2d {
    // The input's points in outline order, then any point GLU had to add where outlines cross.
    std::vector<Vec2> points;
    std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise
};

// Outlines under 3 points are skipped; an empty polygon gives no triangles. Fails on non-finite
// points or when GLU reports an error; more than `max_triangles` triangles is an error too.
Status tessellate_2d(const Polygon2d& polygon, Triangles2d& out, uint64_t max_triangles = uint64_t(1) << 25);

}  // namespace csgray::geometry
