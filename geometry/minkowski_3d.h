// OpenSCAD 2021.01's minkowski() of 3D children (CGALUtils::applyMinkowski): every child is a
// union of convex parts, and the sum of two children is the union of the convex hulls of the
// pairwise vertex sums of every pair of parts. OpenSCAD then unions those hulls with CGAL; here
// they are returned as they are, for the caller to trace the union directly as CSG.
#pragma once
#include <cstdint>
#include <vector>

#include "core/status.h"
#include "core/tree.h"

namespace csgray::geometry {

struct MinkowskiOptions {
    // Checked before allocating: the pairwise sums of one pair of parts, and the parts of a result.
    uint64_t max_points_per_hull = uint64_t(1) << 24;
    uint64_t max_parts = uint64_t(1) << 20;
};

// children_convex_parts[c] is child c as convex closed meshes (only the vertices their triangles
// use count). As OpenSCAD does: children with no part are dropped first; none left gives no part,
// one left is returned unchanged; otherwise the children are folded from the first, each step
// summing every part of the running result with every part of the next child. A pair whose sums
// are 3 points or fewer, or whose hull is flat, adds nothing (it has no volume).
//
// One difference, in the parts only, never in their union: after each step OpenSCAD unions its
// hulls and, for a further child, splits that union into convex parts again (CGAL's
// convex_decomposition_3), while this keeps the hulls themselves, since the sum distributes over
// the union ((A u B) + C = (A + C) u (B + C)). With three or more children the result may
// therefore have more parts than OpenSCAD's decomposition, but covers the same solid.
Status minkowski_3d(const std::vector<std::vector<TriangleMesh>>& children_convex_parts,
                    std::vector<TriangleMesh>& out_parts, const MinkowskiOptions& options = {});

// The sum of a closed solid `solid` of any shape and a convex `convex` (a part of either kind),
// without decomposing the solid into convex pieces as OpenSCAD does with CGAL: for convex B and
// any point b0 of it, A + B = (A + b0) u U_f hull(f + B) over the triangles f of A's surface (a
// point a + b outside A + b0 has, on the segment from b0 to b, a b' with a + b - b' on A's
// surface). So the parts are A moved by B's first corner (not convex) and one convex hull per
// triangle of A, each the hull of its 3 corners plus each of B's corners.
Status minkowski_with_convex(const TriangleMesh& solid, const TriangleMesh& convex, std::vector<TriangleMesh>& out_parts,
                             const MinkowskiOptions& options = {});

}  // namespace csgray::geometry
