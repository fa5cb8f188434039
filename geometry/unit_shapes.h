// The unit shapes the leaves are scaled from, written once: the .FCStd writer's BRep faces, the
// ground truth's meshes and the tessellations below must all mean the same box, cone and torus,
// or a render and its judge would quietly disagree about a corner or a winding.
#pragma once
#include <array>
#include <cstdint>

#include "core/tree.h"

namespace csgray::geometry {

// [0,1]^3: corner i has x = bit 0, y = bit 1, z = bit 2.
std::array<Vec3, 8> unit_box_corners();
// Its six faces, counter-clockwise seen from outside, as indices into unit_box_corners().
inline constexpr uint32_t kUnitBoxQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
// The box as 12 outward triangles, two per quad.
TriangleMesh unit_box_mesh();

// The local frustum (radius r0 at z = 0, r1 at z = 1) with n sides from angle 0; a zero radius
// is an apex, each cap a fan around its centre. Outward.
TriangleMesh unit_cone(double r0, double r1, int n);

// The torus of major radius 1 about z, tube radius `minor` (< 1): `sweep` rings about z from the
// angle `start`, each a circle of `circle` points from angle 0 (outside, in the xz plane). Quads
// split into two outward triangles.
TriangleMesh unit_torus(int sweep, int circle, double minor, double start = 0);

}  // namespace csgray::geometry
