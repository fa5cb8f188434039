// OpenSCAD 2021.01's 2D operations (its clipper-utils.cc and GeometryEvaluator's applyHull2D,
// applyMinkowski2D and OffsetNode), on Clipper's integer grid as OpenSCAD runs them: coordinates
// are multiplied by the fixed CLIPPER_SCALE 2^16 and truncated toward zero on the way in,
// divided by it on the way out, and every result is cleaned (CleanPolygon, outlines under 3
// points dropped) and marked sanitized. Same fill rules, same operand order, same outline order
// (the PolyTree walked depth first), so the points equal OpenSCAD's.
#pragma once
#include <vector>

#include "core/status.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

constexpr double kClipperScale = 65536.0;  // OpenSCAD 2021.01's ClipperUtils::CLIPPER_SCALE
// Coordinates whose scaled magnitude reaches 2^60 (about 1.8e13 units) cannot be represented on
// Clipper's grid with room for the sums a Minkowski sum makes; such outlines are dropped with a
// warning, as OpenSCAD's sanitize skips a polygon failing Clipper's range check. NaN likewise.
constexpr double kClipperMaxScaled = 1152921504606846976.0;  // 2^60

// Clipper's even-odd union of the outlines (OpenSCAD's sanitize, applied to every leaf): no
// crossings, outer outlines counter-clockwise, holes clockwise. An unsanitized input first has
// every outline turned counter-clockwise, as OpenSCAD's fromPolygon2d does.
Polygon2d sanitize_2d(const Polygon2d& polygon, Diagnostics* warnings = nullptr);

// union(), difference() (the first child minus all the others) and intersection() of 2D
// children, non-zero fill on both operands, as OpenSCAD's applyToChildren2D: no children gives
// an empty polygon, one child is returned as it is, an empty child takes part as no outlines
// (so an empty first child of a difference gives nothing). Unsanitized children are sanitized
// first. Intersection runs as a chain of binary intersections, left to right.
enum class BooleanOp { Union, Difference, Intersection };
Polygon2d boolean_2d(BooleanOp op, const std::vector<Polygon2d>& children, Diagnostics* warnings = nullptr);

// Points of `result` (a Clipper result) that are points of `inputs` on Clipper's grid get the
// inputs' exact coordinates back; a grid point two inputs share is left on the grid. A boolean
// of exact outlines (sections of a 3D boolean's operands, projection(cut = true)) then keeps
// OpenSCAD's exact corners wherever no two outlines cross.
void restore_exact_points(Polygon2d& result, const std::vector<Polygon2d>& inputs);

// offset(): r = ... is Round, delta = ... Miter, delta with chamfer = true Square, as Clipper's
// join types. `miter_limit` is OpenSCAD's fixed kOffsetMiterLimit; `arc_tolerance` comes from
// offset_arc_tolerance. The polygon is offset as a closed polygon by delta (negative shrinks).
enum class OffsetJoin { Round, Miter, Square };
constexpr double kOffsetMiterLimit = 1000000.0;  // OffsetNode's miter_limit, never changed by the user
Polygon2d offset_2d(const Polygon2d& polygon, double delta, OffsetJoin join, double miter_limit,
                    double arc_tolerance, Diagnostics* warnings = nullptr);
// |delta| (1 - cos(180 / n)) with n = openscad_fragments(|delta|, $fn, $fs, $fa): the chord
// error that gives a full circle of n segments in Clipper's round joins.
double offset_arc_tolerance(double delta, double fn, double fs, double fa);

// hull() of 2D children: the convex hull of all their points, counter-clockwise from the lowest
// of the leftmost points, collinear points left out (CGAL's convex_hull_2, as OpenSCAD calls it,
// with the same double orientation test). One outline, not marked sanitized (OpenSCAD does not);
// empty when there are no points; one or two points when they are all collinear.
Polygon2d hull_2d(const std::vector<Polygon2d>& children);

// minkowski() of 2D children, as OpenSCAD's ClipperUtils::applyMinkowski: every outline of the
// running result convolved with every outline of the next child as oriented quads, plus each
// operand translated to the first point of each counter-clockwise outline of the other, then the
// non-zero union. One child is returned as it is; an empty child after the first is skipped, yet
// (as in OpenSCAD) when no later child has outlines the result is empty.
Polygon2d minkowski_2d(const std::vector<Polygon2d>& children, Diagnostics* warnings = nullptr);

// Signed area (positive for counter-clockwise), the shoelace sum of every outline.
double signed_area_2d(const Polygon2d& polygon);

}  // namespace csgray::geometry
