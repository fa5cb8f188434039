// The one narrow interface every backend implements: closest hit for a batch of rays.
// Frames, comparisons and benchmarks are built on top of it (core/render_frame.h).
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/flat_scene.h"
#include "core/math.h"
#include "core/status.h"

namespace csgray {

struct Ray {
    Vec3 origin;
    Vec3 direction;  // need not be unit length; t is measured in multiples of it
    double tmin = 0;  // hits at t <= tmin do not count
};

struct RayHit {
    double t = kInfinity;   // kInfinity for a miss
    Vec3 normal;            // unit, pointing out of the solid
    uint32_t primitive = kNoIndex;  // index into FlatScene::primitives
    int32_t id = -1;        // the leaf's input_index (first primitive in the file = 0), -1 for a miss
    uint32_t face = kNoIndex;  // a mesh leaf: the triangle's index in its TriangleMesh; else kNoIndex
    bool hit() const { return primitive != kNoIndex; }
};

struct TraceStats {
    uint64_t rays = 0;
    uint64_t aborted = 0;         // rays stopped by the iteration bound or the stack capacity
    uint32_t max_depth = 0;       // deepest traversal stack used by any ray
    uint32_t max_iterations = 0;  // most automaton steps used by any ray
    double seconds = 0;           // wall time of trace() calls
    void merge(const TraceStats& o);
};

struct RendererOptions {
    int threads = 0;  // 0: all cores
    uint32_t max_iterations = 0;  // 0: default_iteration_bound(scene)
};

// A bound no correct traversal reaches on a sane tree, yet small enough to end a ray quickly.
uint32_t default_iteration_bound(const FlatScene& scene);

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual std::string name() const = 0;
    // Fills hits[i] for rays[i]; thread-safe for concurrent calls on disjoint batches. A failure
    // (a lost GPU device) comes back here, with the rays left as misses: a caller can never take
    // a half-traced batch for a picture.
    virtual Status trace(std::span<const Ray> rays, std::span<RayHit> hits, TraceStats& stats) = 0;
    // What ran the rays, for --stats ("llvmpipe (LLVM 15, 256 bits), OpenGL 4.5"); empty when it
    // is just this process's CPU cores.
    virtual std::string device() const { return {}; }
    // Moves the scene's objects (FlatScene::objects, object -> world) and rebuilds whatever
    // top-level structure depends on them. Not thread-safe against trace().
    virtual Status set_object_transforms(std::span<const Affine> to_world);
};

}  // namespace csgray
