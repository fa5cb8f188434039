// 2D geometry as OpenSCAD 2021.01 holds it (its Polygon2d): closed outlines of points, the
// seam between the 2D nodes (square, circle, polygon, text, offset, 2D booleans and hulls) and
// the extrusions that turn them into meshes. Plain values; every operation is a free function in
// its own file (shapes_2d.h, clipper_2d.h, extrude.h, text_2d.h).
#pragma once
#include <vector>

#include "core/math.h"

namespace csgray::geometry {

struct Vec2 {
    double x = 0, y = 0;
};

// One closed loop; the last point joins the first (never repeated).
struct Outline2d {
    std::vector<Vec2> points;
};

// As a primitive makes it, outlines may overlap or wind either way (OpenSCAD's polygon() with
// paths); once `sanitized` (every Clipper result is) they do not cross, outer boundaries run
// counter-clockwise and holes clockwise, so the filled area is where the winding number is 1.
struct Polygon2d {
    std::vector<Outline2d> outlines;
    bool sanitized = false;
    bool empty() const { return outlines.empty(); }
};

}  // namespace csgray::geometry
