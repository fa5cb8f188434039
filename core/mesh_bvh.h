// The BVH a mesh primitive carries in its local frame, so a 100k-triangle leaf costs a few box
// tests per ray instead of a scan.
#pragma once
#include <vector>

#include "core/flat_scene.h"
#include "core/tree.h"

namespace csgray {

struct MeshBvh {
    std::vector<kernel::CsgBvhNode> nodes;  // nodes[0] is the root; child indices are local
    // The mesh's triangle slots. The first mesh.triangles.size() hold every triangle once (what a
    // scan of the whole mesh reads: the oracle, csg_intersect_mesh never). Without split
    // triangles that is all, in leaf order; with them, the leaves' references follow, a split
    // triangle once in each leaf its pieces went to.
    std::vector<uint32_t> triangle_order;
};

// Binned surface-area heuristic over the references' centroids (the median on the widest axis
// below it past depth 32, and where the bins cannot split), at most 4 references a leaf; the
// depth stays below the tracers' fixed BVH stack (CSG_BVH_STACK) for any triangle count that fits
// in memory.
// A triangle much larger than the mesh's typical one (a fan over a heightmap's flat bottom,
// OpenSCAD's surface()) is cut into pieces first, each with its own box (early split clipping):
// left whole, its box would overlap most of the mesh and be opened by every ray crossing it.
MeshBvh build_mesh_bvh(const TriangleMesh& mesh);

// The boxes the BVH is built over: one per triangle, or one per piece of a split one, tagged
// with the triangle. Exposed for the tests: each box holds its piece of the float triangle.
struct TriangleReference {
    uint32_t triangle;
    Box box;
};
std::vector<TriangleReference> mesh_references(const TriangleMesh& mesh);

// Outward rounding to float, so a stored box never shrinks below the double one.
float round_down(double v);
float round_up(double v);

}  // namespace csgray
