// OpenSCAD 2021.01's 2D primitives (its primitives.cc): square(), circle() and polygon() as the
// outlines it builds, point for point, before anything sanitizes them. Also its degree
// trigonometry, exact at multiples of 30 and 45 degrees, which every 2D and extrusion formula
// of OpenSCAD goes through (the points must match its own to the last bit).
#pragma once
#include <vector>

#include "core/status.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

// OpenSCAD's sin_degrees / cos_degrees (degree_trig.cc): reduced to [0, 360), folded into the
// first quadrant, 30/45/60/90 exact; NaN beyond 2^52 * 360 in magnitude.
double openscad_sin_degrees(double degrees);
double openscad_cos_degrees(double degrees);

// square(size, center): [0,0], [x,0], [x,y], [0,y] (shifted by -size/2 when centered), counter-
// clockwise, already sanitized. Empty unless both sides are positive and finite.
Polygon2d square_2d(Vec2 size, bool center);

// circle(r) with `fragments` points (openscad_fragments(r, $fn, $fs, $fa)): point i at angle
// 360 i / fragments degrees from +x, counter-clockwise, sanitized. Empty unless r is positive and
// finite or when fragments < 1; fragments above kMaxCirclePoints are refused (empty) rather
// than allocated.
constexpr int kMaxCirclePoints = 1 << 24;
Polygon2d circle_2d(double r, int fragments);

// polygon(points, paths): with no paths one outline of all points when there are at least 3
// (else empty); otherwise one outline per path, its points looked up by index. As in OpenSCAD, an
// index out of range is skipped with the warning "Point index I is out of bounds (from
// paths[P][K])" (appended to `warnings` when given) and the outline keeps its other points. A
// non-finite point is an error (OpenSCAD's "Unable to convert points[i] = ... to a vec2 of
// numbers"; it refuses infinities, a NaN would reach Clipper as garbage, so it is refused too) and
// `out` is left empty. The result is not sanitized: sanitize_2d (clipper_2d.h) makes it so, as
// OpenSCAD does for every leaf.
Status polygon_2d(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& paths, Polygon2d& out,
                  Diagnostics* warnings = nullptr);

}  // namespace csgray::geometry
