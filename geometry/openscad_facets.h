// OpenSCAD 2021.01's own faceting of sphere(), cylinder() and a rotate_extrude()d circle, from
// its primitives.cc and Calc::get_fragments_from_r. It is a reimplementation that must match
// openscad bit for bit (tests/importers/openscad/faceted_fidelity_test.cpp compares with its STL), so it
// exists once: the .csg importer's --fidelity faceted, the ground truth's faceted trees and
// anything else that wants "what openscad would have meshed" call these, and none of them goes
// through OpenSCAD text to get it. Point order, face order and winding follow openscad's, so the
// facets turn into the same half-spaces wherever they are used (geometry/polyhedron.h).
#pragma once
#include <vector>

#include "core/tree.h"
#include "geometry/polyhedron.h"

namespace csgray::geometry {

// Get_fragments_from_r, with $fa and $fs first raised to 0.01 as OpenSCAD's PrimitiveNode does:
// 3 below GRID_FINE (2^-20) or for a non-finite $fn; max($fn, 3) truncated when $fn > 0; else
// ceil(max(min(360 / $fa, 2 pi r / $fs), 5)). At most 2^30 (the caller's triangle limit refuses
// far fewer).
int openscad_fragments(double r, double fn, double fs, double fa);

// Points and polygon faces, as OpenSCAD's PolySet holds them before any boolean.
struct Facets {
    std::vector<Vec3> points;
    PolyhedronFaces faces;
};

// sphere(r): (fragments + 1) / 2 rings, ring i at polar angle pi (i + 0.5) / rings, each a
// circle of `fragments` points from angle 0; the top and bottom rings are faces of their own.
int openscad_sphere_rings(int fragments);
Facets openscad_sphere(double r, int fragments);

// cylinder(): circles of r1 at z1 and r2 at z2 (fragments from max(r1, r2), the caller's), a zero
// radius one apex point. At least one radius is positive.
Facets openscad_cylinder(double r1, double r2, double z1, double z2, int fragments);

// rotate_extrude() translate([major, 0]) circle(r = minor): the circle's fragments from minor,
// the sweep's from its largest x (major + minor).
struct TorusFragments {
    int sweep = 0, circle = 0;
};
TorusFragments openscad_torus_fragments(double major, double minor, double fn, double fs, double fa);
// That torus scaled to major radius 1, tube `minor` (< 1): OpenSCAD's full turn starts its rings
// at 180 degrees, the circle at angle 0 (checked against its own export in
// tests/ground_truth/evaluate_test.cpp).
TriangleMesh openscad_unit_torus(const TorusFragments& fragments, double minor);

}  // namespace csgray::geometry
