// The C++ instantiation of the shared single-hit kernel (core/shared/*.glsl.h), the same source
// the GLSL tracer compiles. CPU backends call these; nothing else re-implements traversal.
#pragma once
#include <vector>

#include "core/flat_scene.h"
#include "core/renderer.h"

namespace csgray::kernel {
#define CSG_KERNEL_VOCABULARY
#include "core/kernel_files.h"  // generated from core/shared/kernel_files.cmake
#undef CSG_KERNEL_VOCABULARY
}  // namespace csgray::kernel

namespace csgray::kernel {

// The covered-stretch walk's view of a union (core/kernel_native.h, C++ only): the node's
// grandchildren (a child that is not a union stands for itself), two to four of them, with their
// stored boxes by axis so that one SSE instruction works on all four. One per union node.
struct CsgWalkNode4 {
    float min_x[4], min_y[4], min_z[4], max_x[4], max_y[4], max_z[4];
    uint child[4];  // walk items (csg_cover_walk.glsl.h): a union as its CsgWalkNode4, a sphere as its primitive, else the node
    uint count;     // children used (the other lanes are never reported hit)
    uint unused[3];
};

// What the shared code reads through CSG_CTX_PARAM on the C++ side.
struct CsgSceneView {
    const CsgNode* nodes = nullptr;
    const CsgPrimitive* prims = nullptr;
    const vec4* planes = nullptr;
    const vec4* vertices = nullptr;
    const uvec4* triangles = nullptr;
    const CsgBvhNode* bvh = nullptr;
    const CsgBvhNode* object_nodes = nullptr;  // top level over moving objects (ObjectLevel)
    const CsgObject* objects = nullptr;
    CsgFrame* stack = nullptr;
    uint stack_capacity = 0;
    real flush_tolerance = 0;  // core/flush_tolerance.h (a world distance; 0: only exact ties are one event)
    // The classification lever (docs/traversal.md). Off only to measure or test it: TraceContext
    // reads CSGRAY_CLASSIFY_LEVER=0 from the environment (bench/README's before/after rows).
    bool classify_lever = true;
    // The covered-stretch walk (part of the lever): traced by a second copy of the automaton, used
    // only for scenes with a chain of differences that cut unions (TraceContext scans for one), so
    // the others run the loop compiled without it.
    bool cover_walk = false;  // a view made by hand does not walk (no walk_scale for its margin)
    // With cover_walk: per flat node its CsgWalkNode4 (CSG_NONE but for the unions under a
    // difference's cutter; any other union, or all when null, is expanded one level at a time,
    // as the GLSL build does).
    const CsgWalkNode4* walk_nodes = nullptr;
    const uint* walk_node_of = nullptr;
    // With cover_walk: the largest coordinate of any node's box (the C++ walk's float margin).
    real walk_scale = 0;
};

// A per-thread traversal stack sized from the scene's bound.
class TraceContext {
public:
    explicit TraceContext(const FlatScene& scene);
    const CsgSceneView& view() const { return view_; }
    CsgSceneView& view() { return view_; }

private:
    std::vector<CsgFrame> stack_;
    std::vector<CsgWalkNode4> walk_nodes_;
    std::vector<uint> walk_node_of_;
    CsgSceneView view_;
};

CsgHit trace(const CsgSceneView& ctx, vec3 origin, vec3 dir, real tmin, uint root, uint max_iterations,
             CsgStats& stats);
// The nearest hit over moving objects through their BVH (ctx.object_nodes / ctx.objects).
CsgHit trace_objects(const CsgSceneView& ctx, vec3 origin, vec3 dir, real tmin, uint max_iterations, CsgStats& stats);
CsgHit intersect_primitive(const CsgSceneView& ctx, uint primitive, vec3 origin, vec3 dir, real tmin);
// `tie`: the flush tolerance in units of t (0: only exact ties are one event).
uint decide(uint op, const CsgHit& l, const CsgHit& r, real tie = 0);
uint actions(uint op, uint left_state, uint right_state);  // Table 1 bits (CSG_RET_L ...)

}  // namespace csgray::kernel

namespace csgray {

// The kernel's hit as a renderer reports it: t, the unit normal, the leaf and its input index.
// `leaf` CSG_NONE (or not a primitive of `scene`) is a miss. The GPU's result records call this
// with their fields; CPU callers use the CsgHit form.
// Inline: it runs once per ray on the CPU tracer's hot path.
inline RayHit to_ray_hit(const FlatScene& scene, uint32_t leaf, double t, Vec3 normal, uint32_t face = CSG_NONE) {
    RayHit out;
    if (leaf == CSG_NONE || leaf >= scene.primitives.size()) return out;
    out.t = t;
    out.normal = normalize(normal);
    out.primitive = leaf;
    out.id = int32_t(scene.primitives[leaf].info.y);
    out.face = face;
    return out;
}
inline RayHit to_ray_hit(const FlatScene& scene, const kernel::CsgHit& h) {
    return to_ray_hit(scene, h.leaf, h.t, {h.n.x, h.n.y, h.n.z}, h.face);
}

}  // namespace csgray
