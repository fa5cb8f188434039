// The flat, pointer-free scene every backend consumes: binary CSG nodes in pre-order plus the
// primitive and shape arrays, laid out exactly as the GLSL tracer's shader storage buffers.
#pragma once
#include <string>
#include <vector>

#include "core/math.h"
#include "core/shared/glsl_shim.h"
#include "core/status.h"

namespace csgray::kernel {
#define CSG_KERNEL_LAYOUT
#include "core/kernel_files.h"  // generated from core/shared/kernel_files.cmake
#undef CSG_KERNEL_LAYOUT
}  // namespace csgray::kernel

namespace csgray {

// One independently placed CSG object of a multi-object scene (the operands of the model's root
// union, when the loader is asked to keep them apart). Its subtree's node boxes are in object
// space; `to_world` places it. Renderers that support motion build their top-level BVH over
// objects and rebuild it when the placements change.
struct FlatObject {
    uint32_t root = kNoIndex;  // node index of the object's subtree; kNoIndex: the object is empty
    Affine to_world;           // object -> world; identity as loaded
};

struct FlatScene {
    std::vector<kernel::CsgNode> nodes;  // pre-order binary tree, nodes[0] is the root; empty: no model
    std::vector<kernel::CsgPrimitive> primitives;
    std::vector<kernel::vec4> planes;        // convex polyhedra: xyz outward normal, w offset
    std::vector<kernel::vec4> vertices;      // mesh vertices, local frames
    std::vector<kernel::uvec4> triangles;    // mesh triangles, indices into `vertices`; w: index in its TriangleMesh
    std::vector<kernel::CsgBvhNode> bvh;     // mesh BVH nodes
    std::vector<SourceLocation> provenance;  // per entry of `primitives`
    // Per-triangle colours of meshes that have them (TriangleMesh::triangle_colors), host-only
    // (shading happens on the host): primitive k's triangle f has colour
    // triangle_colors[triangle_colors_first[k] + f]. triangle_colors_first is empty when no mesh
    // has colours, else one entry per primitive, kNoIndex where it has none.
    std::vector<kernel::vec4> triangle_colors;
    std::vector<uint32_t> triangle_colors_first;
    uint32_t height = 0;       // edges on the longest root-to-leaf path
    uint32_t stack_bound = 0;  // traversal frames a ray can need (the GPU sizes its stack from it)
    Box bounds;                // the root node's box (Cameron bounds)
    // Empty unless objects were requested; then nodes[0] is still the whole scene as loaded (a
    // union over the objects' subtrees), valid while every to_world is the identity.
    std::vector<FlatObject> objects;

    bool empty() const { return nodes.empty(); }
};

// A node's stored (float, outward-rounded) box.
inline Box node_box(const kernel::CsgNode& n) {
    return {{n.box_min.x, n.box_min.y, n.box_min.z}, {n.box_max.x, n.box_max.y, n.box_max.z}};
}

}  // namespace csgray
