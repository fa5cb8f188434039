#include "cpu_reference/embree_renderer.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/kernel.h"
#include "core/mesh_bvh.h"
#include "core/object_level.h"

namespace csgray {

namespace {

// What one user geometry knows: the scene and which CSG subtree each of its primitives is.
struct GeometryData {
    const FlatScene* scene = nullptr;
    const std::vector<uint32_t>* roots = nullptr;
    const std::vector<EmbreeRenderer::Placement>* placements = nullptr;  // null: all identity
};

// One ray of a query: the double-precision ray the kernel traces and its best hit so far, found
// by the callback through the float ray's id (the lane's index).
struct Lane {
    kernel::vec3 origin, dir;
    double tmin = 0;
    kernel::CsgHit best;
    uint32_t aborted = 0;  // once per ray, however many of its candidates stopped early
};

// Embree hands our context pointer back to the callbacks unchanged, so a context that starts
// with RTCIntersectContext can carry the lanes, the traversal stack and the counters.
struct CallContext {
    RTCIntersectContext base;
    const kernel::CsgSceneView* view = nullptr;
    uint32_t max_iterations = 0;
    Lane* lanes = nullptr;
    uint32_t max_depth = 0, max_steps = 0;
};

void csg_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* data = static_cast<const GeometryData*>(args->geometryUserPtr);
    const kernel::CsgNode& n = data->scene->nodes[(*data->roots)[args->primID]];
    if (data->placements && !(*data->placements)[args->primID].identity) {
        // A moved object: the world box of its object-space box's eight corners.
        Box b = transformed((*data->placements)[args->primID].to_world, node_box(n));
        *args->bounds_o = RTCBounds{round_down(b.min.x), round_down(b.min.y), round_down(b.min.z), 0,
                                    round_up(b.max.x),   round_up(b.max.y),   round_up(b.max.z),   0};
        return;
    }
    *args->bounds_o = RTCBounds{n.box_min.x, n.box_min.y, n.box_min.z, 0, n.box_max.x, n.box_max.y, n.box_max.z, 0};
}

kernel::vec3 to_kernel(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3 from_kernel(kernel::vec3 v) { return {v.x, v.y, v.z}; }

// One candidate of one lane: the kernel's hit of the subtree at `root` (in its object's frame
// when `place` is given), kept in the lane when nearer than its best. Shared by the Embree
// callback and the direct path, so both do the same arithmetic. True when the best changed.
inline bool trace_candidate(const kernel::CsgSceneView& view, uint32_t max_iterations, uint32_t root,
                            const EmbreeRenderer::Placement* place, Lane& lane, uint32_t& max_depth,
                            uint32_t& max_steps) {
    kernel::CsgStats stats{};
    kernel::vec3 origin = lane.origin, dir = lane.dir;
    if (place) {
        // Into the object's frame without renormalising: t stays the world t.
        origin = to_kernel(place->to_object.point(from_kernel(lane.origin)));
        dir = to_kernel(place->to_object.vector(from_kernel(lane.dir)));
    }
    kernel::CsgHit h = kernel::trace(view, origin, dir, lane.tmin, root, max_iterations, stats);
    if (place && h.leaf != CSG_NONE) {
        // Normals leave by the transposed inverse: columns of to_object's 3x3 part.
        const auto& m = place->to_object.m;
        kernel::vec3 n = h.n;
        h.n = {m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z, m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
               m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z};
    }
    max_depth = std::max(max_depth, stats.max_depth);
    max_steps = std::max(max_steps, stats.iterations);
    lane.aborted |= stats.aborted;
    if (h.leaf == CSG_NONE || h.t >= lane.best.t) return false;
    lane.best = h;
    return true;
}

void csg_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* data = static_cast<const GeometryData*>(args->geometryUserPtr);
    auto* ctx = reinterpret_cast<CallContext*>(args->context);
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    const EmbreeRenderer::Placement* place =
        data->placements && !(*data->placements)[args->primID].identity ? &(*data->placements)[args->primID] : nullptr;
    const uint32_t root = (*data->roots)[args->primID];
    // Embree calls back with N rays (one, from rtcIntersect1); the kernel is scalar.
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        Lane& lane = ctx->lanes[RTCRayN_id(rays, args->N, i)];
        if (!trace_candidate(*ctx->view, ctx->max_iterations, root, place, lane, ctx->max_depth, ctx->max_steps))
            continue;
        // Embree's float tfar only prunes its BVH; rounding up keeps every closer candidate alive.
        RTCRayN_tfar(rays, args->N, i) = round_up(lane.best.t);
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_primID(hits, args->N, i) = args->primID;
    }
}

RTCScene build_scene(RTCDevice device, GeometryData* data, bool moving) {
    RTCScene scene = rtcNewScene(device);
    // User geometry: Embree builds its BVH over our boxes and calls csg_intersect per candidate.
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, unsigned(data->roots->size()));
    rtcSetGeometryUserData(geom, data);
    rtcSetGeometryBoundsFunction(geom, csg_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, csg_intersect);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    // A static scene is built once and traced for many frames: high quality. Objects that move
    // rebuild it every frame: a dynamic scene with a fast build.
    if (moving) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(scene, moving ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH);
    rtcCommitScene(scene);
    return scene;
}

bool inside_box(const kernel::CsgNode& n, Vec3 p) {
    return p.x >= n.box_min.x && p.y >= n.box_min.y && p.z >= n.box_min.z && p.x <= n.box_max.x &&
           p.y <= n.box_max.y && p.z <= n.box_max.z;
}

}  // namespace

struct EmbreeRenderer::Impl {
    RTCDevice device = nullptr;
    GeometryData whole_data, outside_data;
    RTCScene whole = nullptr, outside = nullptr;
    tbb::enumerable_thread_specific<std::unique_ptr<kernel::TraceContext>> contexts;
};

EmbreeRenderer::EmbreeRenderer(const FlatScene& scene, RendererOptions options)
    : scene_(scene), options_(options), impl_(std::make_unique<Impl>()) {
    if (options_.max_iterations == 0) options_.max_iterations = default_iteration_bound(scene);
    if (scene.empty()) return;
    if (!scene.objects.empty()) {
        // The scene's own objects: one Embree primitive each, exact for the same reason as the
        // union split below (the scene is the union of its objects).
        for (size_t k = 0; k < scene.objects.size(); ++k)
            if (scene.objects[k].root != kNoIndex) {
                outside_roots_.push_back(scene.objects[k].root);
                object_of_root_.push_back(uint32_t(k));
            }
        placements_.resize(outside_roots_.size());
    }
    // Split the root's union chain into operands. Exact for rays that start outside the root
    // box: such a ray is outside every operand, so each operand's first crossing is an entry,
    // the union's first crossing is the nearest of them, and Embree's closest-hit search over
    // the operands computes exactly that min.
    std::vector<uint32_t> todo;
    if (scene.objects.empty()) todo.push_back(0);
    while (!todo.empty()) {
        uint32_t n = todo.back();
        todo.pop_back();
        const auto& info = scene.nodes[n].info;
        if (info.x == CSG_UNION) {
            todo.push_back(info.z);
            todo.push_back(info.y);
        } else {
            outside_roots_.push_back(n);
        }
    }
    // A device per renderer: Embree's own thread pool is not used (we call rtcIntersect1 from TBB).
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
    impl_->whole_data = {&scene_, &whole_root_};
    impl_->outside_data = {&scene_, &outside_roots_, placements_.empty() ? nullptr : &placements_};
    impl_->whole = build_scene(impl_->device, &impl_->whole_data, false);
    impl_->outside = outside_roots_.size() > 1 || !placements_.empty()
                         ? build_scene(impl_->device, &impl_->outside_data, !placements_.empty())
                         : impl_->whole;
}

Status EmbreeRenderer::set_object_transforms(std::span<const Affine> to_world) {
    if (Status st = check_object_transforms(scene_, to_world); !st.ok) return st;
    if (scene_.objects.empty()) return Status::success();
    moving_ = false;
    for (size_t i = 0; i < outside_roots_.size(); ++i) {
        const Affine& m = to_world[object_of_root_[i]];
        Placement& p = placements_[i];
        p.to_world = m;
        p.to_object = inverse(m);
        p.identity = m.m == Affine{}.m;
        moving_ |= !p.identity;
    }
    if (impl_->outside && impl_->outside != impl_->whole) {
        // Embree re-reads every user primitive's bounds and rebuilds its BVH: the top level.
        RTCGeometry geom = rtcGetGeometry(impl_->outside, 0);
        rtcCommitGeometry(geom);
        rtcCommitScene(impl_->outside);
    }
    return Status::success();
}

EmbreeRenderer::~EmbreeRenderer() {
    if (impl_->outside && impl_->outside != impl_->whole) rtcReleaseScene(impl_->outside);
    if (impl_->whole) rtcReleaseScene(impl_->whole);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

namespace {

constexpr size_t kRun = 64;  // rays per lane array

void set_float_ray(RTCRay& out, const Ray& r, unsigned id) {
    out.org_x = float(r.origin.x), out.org_y = float(r.origin.y), out.org_z = float(r.origin.z);
    out.dir_x = float(r.direction.x), out.dir_y = float(r.direction.y), out.dir_z = float(r.direction.z);
    out.tnear = std::max(0.0f, round_down(r.tmin));
    out.tfar = INFINITY;
    out.time = 0;
    out.mask = 0xffffffffu;
    out.id = id;
    out.flags = 0;
}

}  // namespace

Status EmbreeRenderer::trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) {
    auto start = std::chrono::steady_clock::now();
    struct Local {
        uint32_t max_depth = 0, max_steps = 0;
        uint64_t aborted = 0;
    };
    tbb::enumerable_thread_specific<Local> locals;
    auto body = [&](const tbb::blocked_range<size_t>& range) {
        if (scene_.empty()) {
            for (size_t i = range.begin(); i != range.end(); ++i) hits[i] = RayHit{};
            return;
        }
        auto& context = impl_->contexts.local();
        if (!context) context = std::make_unique<kernel::TraceContext>(scene_);
        Local& local = locals.local();
        Lane lanes[kRun];
        // The whole scene is one user primitive (the root, unmoved): Embree's BVH over it is then a
        // lone leaf, which it hands every ray without a box test (callgrind: one callback per ray),
        // so calling the kernel here gives the same hits without Embree's ~220 instructions a ray
        // (bench/README, issue 22, fourth round). Rays for the outside scene still go through
        // Embree; when that scene is the whole one too, every ray goes direct. The two loops are
        // separate so the Embree path keeps its per-ray cost.
        const bool all_direct = impl_->outside == impl_->whole;  // no objects, so nothing moved
        const RTCScene outside = impl_->outside;
        for (size_t first = range.begin(); first < range.end(); first += kRun) {
            const size_t n = std::min(kRun, range.end() - first);
            CallContext ctx;
            rtcInitIntersectContext(&ctx.base);
            ctx.view = &context->view();
            ctx.max_iterations = options_.max_iterations;
            ctx.lanes = lanes;
            auto start_lane = [&](size_t k) -> const Ray& {
                const Ray& r = rays[first + k];
                lanes[k].origin = to_kernel(r.origin);
                lanes[k].dir = to_kernel(r.direction);
                lanes[k].tmin = r.tmin;
                lanes[k].best.t = CSG_INF;
                lanes[k].best.leaf = CSG_NONE;
                lanes[k].aborted = 0;
                return r;
            };
            if (all_direct) {
                for (size_t k = 0; k < n; ++k) {
                    start_lane(k);
                    trace_candidate(*ctx.view, ctx.max_iterations, 0, nullptr, lanes[k], ctx.max_depth, ctx.max_steps);
                }
            } else {
                for (size_t k = 0; k < n; ++k) {
                    const Ray& r = start_lane(k);
                    // Once objects have moved, nodes[0] (the scene as loaded) is stale: the objects are
                    // the scene. That stays exact for rays starting inside an object unless objects
                    // overlap there.
                    Vec3 start_point = r.origin + r.direction * r.tmin;
                    if (!moving_ && inside_box(scene_.nodes[0], start_point)) {
                        trace_candidate(*ctx.view, ctx.max_iterations, 0, nullptr, lanes[k], ctx.max_depth,
                                        ctx.max_steps);
                        continue;
                    }
                    RTCRayHit single;
                    set_float_ray(single.ray, r, unsigned(k));
                    single.hit = RTCHit{};  // no field left for Embree to read uninitialised
                    single.hit.geomID = single.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                    // One ray a call: packets and streams were measured and did not pay (bench/README,
                    // "Issue 22 point 2: levers").
                    rtcIntersect1(outside, &ctx.base, &single);
                }
            }
            local.max_depth = std::max(local.max_depth, ctx.max_depth);
            local.max_steps = std::max(local.max_steps, ctx.max_steps);
            // The lanes hold the nearest hit in double precision; Embree's own record is only its pruning.
            for (size_t k = 0; k < n; ++k) {
                local.aborted += lanes[k].aborted != 0;
                hits[first + k] = to_ray_hit(scene_, lanes[k].best);
            }
        }
    };
    // A task arena caps the threads for --threads without touching TBB's global state.
    tbb::task_arena arena(options_.threads > 0 ? options_.threads : tbb::task_arena::automatic);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 256), body); });
    for (const Local& l : locals) {
        stats.max_depth = std::max(stats.max_depth, l.max_depth);
        stats.max_iterations = std::max(stats.max_iterations, l.max_steps);
        stats.aborted += l.aborted;
    }
    stats.rays += rays.size();
    stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return Status::success();
}

}  // namespace csgray
