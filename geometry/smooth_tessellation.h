// Curved unit leaves inscribed to a stated chord error, for judging the smooth fidelity: the
// exact tracers see the true surface, so the mesh they are compared with must be provably within
// a known distance of it, not merely "fine enough". Each bound is derived beside its code and
// checked by sampling in tests/geometry/. The error is in the unit shape's own frame; the caller
// divides a world-space bound by the transform's largest stretch.
#pragma once
#include "core/tree.h"

namespace csgray::geometry {

// Segments of a circle of radius r whose chords stay within e of it (at least `minimum`, at
// most 1e5; `minimum` when r <= e).
int chord_segments(double r, double e, int minimum);

// The unit sphere, latitude-longitude from the poles, every facet within e of it (e capped at
// 0.5; at most 4096 x 2048 quads).
TriangleMesh smooth_unit_sphere(double e);

// unit_cone(r0, r1, n) (radii at most 1) with n sides whose chords sag by at most e.
TriangleMesh smooth_unit_cone(double r0, double r1, double e);

// The unit torus (major 1) within e: half the budget to each direction, as the two sags add up
// at a quad's centre. A horn torus (minor 1) pinches at its centre, which no manifold mesh can;
// its tube is pulled in by min(e, 1e-6).
TriangleMesh smooth_unit_torus(double minor, double e);

}  // namespace csgray::geometry
