#include "core/kernel.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/flush_tolerance.h"
#include "core/kernel_native.h"

// The scene's flush tolerance as the shared kernel reads it (GLSL: a uniform, glsl_buffers.glsl).
#define CSG_FLUSH_TOLERANCE ctx.flush_tolerance
#define CSG_CLASSIFY_LEVER ctx.classify_lever

namespace csgray::kernel {
// Internal linkage: the shared functions exist once, behind the wrappers below.
namespace {
// The automaton twice: without the covered-stretch walk (its mere call in the loop costs City and
// Satellites 4-5% more instructions per step, measured with cachegrind), and with it, for scenes
// where it can run (csg_chain_cover's chains).
#define CSG_COVER_WALK false
#define CSG_KERNEL_FUNCTIONS
#include "core/kernel_files.h"  // generated from core/shared/kernel_files.cmake
#undef CSG_KERNEL_FUNCTIONS
#undef CSG_COVER_WALK
namespace walking {
#define CSG_COVER_WALK true
#include "core/shared/csg_traversal.glsl.h"
#undef CSG_COVER_WALK
}  // namespace walking

// A difference whose first operand is a difference and one of whose operands is an operation:
// where csg_chain_cover can walk more than one union (the optimized cheese: block - G1 - G2 ...).
bool has_chain(const FlatScene& scene) {
    const auto& n = scene.nodes;
    for (const CsgNode& node : n) {
        if (node.info.x != CSG_DIFFERENCE || n[node.info.y].info.x != CSG_DIFFERENCE) continue;
        if (n[node.info.z].info.x != CSG_LEAF || n[n[node.info.y].info.z].info.x != CSG_LEAF) return true;
    }
    return false;
}
// One CsgWalkNode4 per union node, for the covered-stretch walk: two binary levels expanded at
// once, their boxes tested by one SSE test (core/kernel_native.h). Built per context, only for
// scenes that walk (a few thousand unions: well under a millisecond).
// Also the largest coordinate of any node's box (CsgSceneView::walk_scale).
real build_walk_nodes(const FlatScene& scene, std::vector<CsgWalkNode4>& wide, std::vector<uint>& wide_of) {
    const auto& n = scene.nodes;
    wide_of.assign(n.size(), CSG_NONE);
    // Only the unions a chain's walk expands: those reached from a difference's cutter through
    // unions alone (the walk fails on any other operation). The rest of a large model gets no
    // copy per thread; a union without one is expanded a level at a time, with the same hits.
    std::vector<char> walked(n.size(), 0);
    std::vector<uint> todo;
    for (const CsgNode& node : n)
        if (node.info.x == CSG_DIFFERENCE) todo.push_back(node.info.z);
    while (!todo.empty()) {
        const uint k = todo.back();
        todo.pop_back();
        if (n[k].info.x != CSG_UNION || walked[k]) continue;
        walked[k] = 1;
        todo.push_back(n[k].info.y);
        todo.push_back(n[k].info.z);
    }
    uint count = 0;
    float scale = 0;
    for (size_t i = 0; i < n.size(); ++i) {
        if (walked[i]) wide_of[i] = count++;
        for (float c : {n[i].box_min.x, n[i].box_min.y, n[i].box_min.z, n[i].box_max.x, n[i].box_max.y, n[i].box_max.z})
            scale = std::max(scale, std::fabs(c));
    }
    wide.assign(count, CsgWalkNode4{});
    for (size_t i = 0; i < n.size(); ++i) {
        if (wide_of[i] == CSG_NONE) continue;
        CsgWalkNode4& w = wide[wide_of[i]];
        uint entries[4];
        uint k = 0;
        for (uint c : {n[i].info.y, n[i].info.z}) {
            if (n[c].info.x == CSG_UNION) {
                entries[k++] = n[c].info.y;
                entries[k++] = n[c].info.z;
            } else {
                entries[k++] = c;
            }
        }
        w.count = k;
        for (uint j = 0; j < k; ++j) {
            const CsgNode& e = n[entries[j]];
            // Ready-made walk items (csg_cover_walk.glsl.h's encoding): what the walk does with the
            // child needs no node record read when it is popped.
            if (e.info.x == CSG_UNION) w.child[j] = (wide_of[entries[j]] << 4u) | CSG_WALK_WIDE;
            else if (e.info.x == CSG_LEAF && scene.primitives[e.info.y].info.x == CSG_PRIM_SPHERE) w.child[j] = (e.info.y << 4u) | CSG_WALK_SPHERE;
            else w.child[j] = (entries[j] << 4u) | CSG_WALK_NODE;
            w.min_x[j] = e.box_min.x, w.min_y[j] = e.box_min.y, w.min_z[j] = e.box_min.z;
            w.max_x[j] = e.box_max.x, w.max_y[j] = e.box_max.y, w.max_z[j] = e.box_max.z;
        }
    }
    return scale;
}
}  // namespace

// CSGRAY_CLASSIFY_LEVER=0 turns the lever off, to measure it. Read once per process, not once
// per context (each renderer makes one per thread and frame); the kernel tests the flag only
// after the rarer conditions of the lever's branch, never per step.
static bool classify_lever_from_environment() {
    static const bool on = [] {
        const char* lever = std::getenv("CSGRAY_CLASSIFY_LEVER");
        return !(lever && std::strcmp(lever, "0") == 0);
    }();
    return on;
}

TraceContext::TraceContext(const FlatScene& scene) : stack_(std::max<uint32_t>(scene.stack_bound, 1)) {
    view_.nodes = scene.nodes.data();
    view_.prims = scene.primitives.data();
    view_.planes = scene.planes.data();
    view_.vertices = scene.vertices.data();
    view_.triangles = scene.triangles.data();
    view_.bvh = scene.bvh.data();
    view_.stack = stack_.data();
    view_.stack_capacity = uint(stack_.size());
    view_.flush_tolerance = flush_tolerance(scene);
    view_.classify_lever = classify_lever_from_environment();
    // Walk items hold an index in 28 bits (csg_cover_walk.glsl.h); a larger scene traces without.
    view_.cover_walk = has_chain(scene) && scene.nodes.size() < (size_t(1) << 28) && scene.primitives.size() < (size_t(1) << 28);
#ifdef CSG_NATIVE_WALK_BOXES
    if (view_.cover_walk) {
        view_.walk_scale = build_walk_nodes(scene, walk_nodes_, walk_node_of_);
        view_.walk_nodes = walk_nodes_.data();
        view_.walk_node_of = walk_node_of_.data();
    }
#endif
}

CsgHit trace(const CsgSceneView& ctx, vec3 origin, vec3 dir, real tmin, uint root, uint max_iterations,
             CsgStats& stats) {
    if (ctx.cover_walk) return walking::csg_trace(ctx, origin, dir, tmin, root, max_iterations, stats);
    return csg_trace(ctx, origin, dir, tmin, root, max_iterations, stats);
}

CsgHit trace_objects(const CsgSceneView& ctx, vec3 origin, vec3 dir, real tmin, uint max_iterations, CsgStats& stats) {
    return csg_trace_objects(ctx, origin, dir, tmin, max_iterations, stats);
}

CsgHit intersect_primitive(const CsgSceneView& ctx, uint primitive, vec3 origin, vec3 dir, real tmin) {
    return csg_intersect_primitive(ctx, primitive, origin, dir, tmin);
}

uint decide(uint op, const CsgHit& l, const CsgHit& r, real tie) { return csg_decide(op, l, r, tie); }

uint actions(uint op, uint left_state, uint right_state) { return csg_actions(op, left_state, right_state); }

}  // namespace csgray::kernel
