// Where a whole line (every t, not only t > tmin) meets one primitive's surface, in the
// primitive's local frame. Written from scratch in double for the oracle: it shares nothing with
// the single-hit tracer's primitive code, so a bug there cannot hide by repeating itself here.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/flat_scene.h"
#include "core/math.h"

namespace csgray::oracle {

struct LocalCrossing {
    double t = 0;
    Vec3 normal;        // local frame, outward of the primitive, not normalised
    bool enter = false;  // the line enters the primitive here (for meshes: the triangle faces it)
};

// The line's part inside a convex solid is one interval; either end may be infinite (an
// unbounded polyhedron), and an interval of zero length (a tangent) counts as empty.
struct LineInterval {
    double t_in = kInfinity, t_out = -kInfinity;
    Vec3 n_in, n_out;  // outward normals of the surfaces at the two ends

    bool empty() const { return !(t_in < t_out); }
    // Membership just after t: a crossing at exactly t has already happened.
    bool contains_after(double t) const { return !empty() && t_in <= t && t < t_out; }
};

struct HalfSpace {
    Vec3 normal;  // outward, any length
    double offset = 0;  // inside: dot(normal, x) <= offset
};

LineInterval clip_half_spaces(std::span<const HalfSpace> planes, Vec3 o, Vec3 d);
LineInterval box_interval(Vec3 o, Vec3 d);
LineInterval sphere_interval(Vec3 o, Vec3 d);
LineInterval cone_interval(double r0, double r1, Vec3 o, Vec3 d);
// Every triangle the line passes through, edges and vertices inclusive with a hair of slack (a
// hit on a shared edge appears once per triangle, a near miss may appear too), unsorted.
std::vector<LocalCrossing> mesh_crossings(const FlatScene& scene, const kernel::CsgPrimitive& prim,
                                          Vec3 o, Vec3 d);
std::vector<HalfSpace> convex_half_spaces(const FlatScene& scene, const kernel::CsgPrimitive& prim);

struct PrimitiveLine {
    bool is_interval = true;  // every kind but the mesh and the torus
    LineInterval interval;    // is_interval only
    std::vector<LocalCrossing> crossings;  // all of them, sorted by t
};

PrimitiveLine primitive_line(const FlatScene& scene, uint32_t primitive, Vec3 o_local, Vec3 d_local);

}  // namespace csgray::oracle
