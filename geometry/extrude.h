// linear_extrude() and rotate_extrude() of a 2D polygon into a closed triangle mesh, as OpenSCAD
// 2021.01's extrudePolygon and rotatePolygon (GeometryEvaluator.cc) build them: the same rings
// of points (its degree trigonometry, its slice and fragment counts, its start angles), the same
// wall triangles (its diagonal choice), caps filled by tessellate_2d. Unlike OpenSCAD's PolySet
// the result is welded: equal points are one vertex, the caps reuse the end rings' points (which
// OpenSCAD recomputes with a different product, off by an ulp at most), triangles that welding
// collapsed are dropped; triangles wind counter-clockwise seen from outside.
#pragma once
#include "core/limits.h"
#include "core/status.h"
#include "core/tree.h"
#include "geometry/polygon2d.h"

namespace csgray::geometry {

struct LinearExtrude {
    double height = 100;   // OpenSCAD's default; <= 0 gives an empty mesh, as in OpenSCAD
    bool center = false;   // z from -height/2 to height/2 instead of 0 to height
    double twist = 0;      // degrees, clockwise seen from above (the top turned by -twist)
    int slices = 0;        // <= 0: OpenSCAD's rule (linear_extrude_slices)
    Vec2 scale{1, 1};      // of the top; negative components are taken as 0, as OpenSCAD does
    double fn = 0, fs = 2, fa = 12;  // $fn, $fs, $fa, for the default slices
    Limits limits;         // mesh_triangles bounds the output before it is allocated
};

// OpenSCAD's slice count: `slices` when positive; with twist Calc::get_helix_slices (or
// get_conical_helix_slices for a uniform scale other than 1) from the largest distance of a
// point to the origin; with a non-uniform scale and no twist Calc::get_diagonal_slices; else 1.
// Saturates at 2^31 - 1 where OpenSCAD's arithmetic would overflow.
int linear_extrude_slices(const Polygon2d& polygon, const LinearExtrude& params);

// Empty `out` for an empty polygon or a height <= 0. The polygon is extruded as it is, as OpenSCAD
// does: sanitized (every Clipper result and leaf is) or a hull's single outline. Errors: a non-finite height, twist or scale, a
// non-finite point, more triangles than params.limits allows, a tessellation failure.
Status linear_extrude_mesh(const Polygon2d& polygon, const LinearExtrude& params, TriangleMesh& out);

struct RotateExtrude {
    double angle = 360;  // degrees; taken as 360 when <= -360 or > 360; 0 gives an empty mesh
    double fn = 0, fs = 2, fa = 12;
    Limits limits;
};

// OpenSCAD's fragment count: max(openscad_fragments(max x - min x, ...) * |angle| / 360, 1),
// where the range includes x = 0 (so it is the largest |x| of a shape on one side).
int rotate_extrude_fragments(const Polygon2d& polygon, const RotateExtrude& params);

// The 2D plane is the xz plane (2D y is z). A full turn starts its rings on the -x axis; a partial
// one starts on +x, turns counter-clockwise seen from above for a positive angle and has start
// and end caps. A shape with points on both sides of the
// y axis is refused with OpenSCAD's error "all points for rotate_extrude() must have the same X
// coordinate sign (range is A -> B)". Empty `out` for an empty polygon or angle 0.
Status rotate_extrude_mesh(const Polygon2d& polygon, const RotateExtrude& params, TriangleMesh& out);

// The enclosed volume by the divergence theorem: positive when the mesh is closed and its
// triangles wind counter-clockwise from outside.
double signed_volume(const TriangleMesh& mesh);

}  // namespace csgray::geometry
