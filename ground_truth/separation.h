// Whether two solids are apart, judged by a plane between them: if the corners of A and of B
// project onto some direction as intervals with a gap, no point of A is a point of B. A union
// of such operands needs no corefinement (their meshes are appended), a difference leaves the
// first operand as it is, an intersection is empty. Plain C++, no CGAL.
#pragma once
#include <vector>

#include "core/math.h"
#include "core/tree.h"

namespace csgray::ground_truth {

// The corners' interval along each direction of a fixed list.
struct Extent {
    std::vector<double> lo, hi;
    double scale = 0;  // the largest |coordinate| of a corner: what the rounding is relative to
};

// World axes, then the axes of the leaves' transforms (a rotated Menger sponge's cubes are apart
// along their own axes, not the world's), without near-duplicates, at most `limit` in all.
std::vector<Vec3> separation_directions(const Tree& tree, size_t limit = 12);

Extent extent_of(const std::vector<Vec3>& points, const std::vector<Vec3>& directions);

// A gap along some direction wider than the rounding of the corners (the corners are doubles
// within a few ulps of the exact ones): touching solids are never called apart.
bool separated(const Extent& a, const Extent& b);

}  // namespace csgray::ground_truth
