// The all-intersections oracle: per ray, every crossing of every primitive, then the CSG tree's
// membership re-evaluated after each crossing; the first change of the root's membership is the
// hit. Slow (every primitive, every triangle, for every ray) and deliberately simple, so the
// tests can trust it as the judge of the single-hit tracers.
#pragma once
#include <cstdint>
#include <vector>

#include "core/flat_scene.h"
#include "core/math.h"
#include "core/renderer.h"

namespace csgray {

struct Crossing {
    double t = 0;
    uint32_t primitive = 0;  // index into FlatScene::primitives
    Vec3 normal;             // world space, unit, outward of that primitive (not of the CSG solid)
    bool enter = false;      // the ray enters the primitive here (meshes: the triangle faces it)
};

// Crossings the tree's membership is re-evaluated after, not necessarily distinct surfaces:
// closer than this relative to |t| they are one event (rounding, shared faces, a mesh edge
// crossing two triangles).
bool same_crossing_time(double a, double b);

// Every primitive-surface crossing with t > ray.tmin, sorted by t, then primitive index.
// A mesh edge or vertex crossing appears once per triangle through it.
std::vector<Crossing> oracle_crossings(const FlatScene& scene, const Ray& ray);

// Whether a world-space point lies in the CSG solid (closed primitives; meshes by parity).
bool oracle_inside(const FlatScene& scene, Vec3 point);

// The closest t > ray.tmin where the ray passes from outside the solid to inside or back.
// Crossings of different primitives within the scene's flush tolerance (core/flush_tolerance.h)
// along the ray are one event, as the tracers treat flush faces (docs/traversal.md).
// Membership at the start is that just after tmin: a ray starting on a surface and going in
// starts inside.
RayHit oracle_trace(const FlatScene& scene, const Ray& ray);

}  // namespace csgray
