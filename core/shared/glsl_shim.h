// C++ side of the GLSL-compatible subset the shared kernel (*.glsl.h) is written in.
// GLSL has vec3/uvec4/inout/min/max built in; here they are small value types in
// namespace csgray::kernel. Computation runs in double on the CPU (the reference) and in float on
// the GPU: `real` is the one name for both. Storage types (vec4, uvec4) are 32-bit on both sides,
// so the flat arrays upload to shader storage buffers byte for byte.
#pragma once
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>  // SSE and SSE2
#endif

namespace csgray::kernel {

using uint = std::uint32_t;
using real = double;
#define CSG_REAL_EPSILON 2.220446049250313e-16  // double's machine epsilon: stops the torus root refinement

struct vec3 {
    real x = 0, y = 0, z = 0;
    vec3() = default;
    explicit vec3(real s) : x(s), y(s), z(s) {}
    vec3(real a, real b, real c) : x(a), y(b), z(c) {}
};
inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator-(vec3 a) { return {-a.x, -a.y, -a.z}; }
inline vec3 operator*(vec3 a, vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline vec3 operator*(vec3 a, real s) { return {a.x * s, a.y * s, a.z * s}; }
inline vec3 operator*(real s, vec3 a) { return a * s; }
inline vec3 operator/(vec3 a, real s) { return {a.x / s, a.y / s, a.z / s}; }
inline real dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline vec3 cross(vec3 a, vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline real length(vec3 a) { return std::sqrt(dot(a, a)); }
inline vec3 normalize(vec3 a) { return a / length(a); }
inline real min(real a, real b) { return a < b ? a : b; }
inline real max(real a, real b) { return a > b ? a : b; }
inline uint min(uint a, uint b) { return a < b ? a : b; }
inline uint max(uint a, uint b) { return a > b ? a : b; }
inline vec3 min(vec3 a, vec3 b) { return {min(a.x, b.x), min(a.y, b.y), min(a.z, b.z)}; }
inline vec3 max(vec3 a, vec3 b) { return {max(a.x, b.x), max(a.y, b.y), max(a.z, b.z)}; }
inline real abs(real a) { return std::fabs(a); }
inline real sqrt(real a) { return std::sqrt(a); }
inline real pow(real a, real b) { return std::pow(a, b); }

struct vec4 {
    float x = 0, y = 0, z = 0, w = 0;
};
struct uvec4 {
    uint x = 0, y = 0, z = 0, w = 0;
};

#if defined(__SSE2__)
// csg_primitives.glsl.h's csg_box_entry with x and y in one SSE2 register: subtraction,
// multiplication, min and max are the same IEEE operations lane by lane (minpd/maxpd return the
// second operand on ties and NaN, as `a < b ? a : b` does), and the maxima and minima are taken
// in the shared function's order, so every result has the same bits. About half the
// instructions of the scalar form, which the compiler does not vectorise itself; the box test is
// the commonest operation of the automaton and of the covered-stretch walk.
#define CSG_NATIVE_BOX_ENTRY
inline real csg_box_entry(vec4 bmin, vec4 bmax, vec3 o, vec3 inv_d, real tmin) {
    const __m128d oxy = _mm_set_pd(o.y, o.x);
    const __m128d ixy = _mm_set_pd(inv_d.y, inv_d.x);
    const __m128d bxy_min = _mm_cvtps_pd(_mm_loadu_ps(&bmin.x));
    const __m128d bxy_max = _mm_cvtps_pd(_mm_loadu_ps(&bmax.x));
    const __m128d a = _mm_mul_pd(_mm_sub_pd(bxy_min, oxy), ixy);
    const __m128d b = _mm_mul_pd(_mm_sub_pd(bxy_max, oxy), ixy);
    const __m128d lo = _mm_min_pd(a, b);
    const __m128d hi = _mm_max_pd(a, b);
    const real az = (real(bmin.z) - o.z) * inv_d.z;
    const real bz = (real(bmax.z) - o.z) * inv_d.z;
    const real lo_z = az < bz ? az : bz;
    const real hi_z = az > bz ? az : bz;
    const real lo_x = _mm_cvtsd_f64(lo), lo_y = _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo));
    const real hi_x = _mm_cvtsd_f64(hi), hi_y = _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
    const real xy_near = lo_x > lo_y ? lo_x : lo_y;
    const real z_near = lo_z > tmin ? lo_z : tmin;
    const real t_near = xy_near > z_near ? xy_near : z_near;
    const real xy_far = hi_x < hi_y ? hi_x : hi_y;
    const real t_far = xy_far < hi_z ? xy_far : hi_z;
    return t_near <= t_far ? t_near : 1e30;  // CSG_INF (csg_layout.glsl.h; kernel.cpp checks it)
}

// The covered-stretch walk's box test (csg_cover_walk.glsl.h), in float, one box per SSE
// register: a third of the double test's instructions. The walk's answer depends on a box only
// through whether the leaves below it can cross the ray after `tmin` and how early (docs/traversal.md,
// "Walking the covered stretch"), so a test that sees each box a little larger is exact for it:
// every box is grown by delta in every axis (folded into the origin, below), and delta bounds the
// float rounding, so the float interval contains the double one.
// Why that bound holds: t' = fl(fl(b - o') * inv) is the exact t of a plane b~ with
// |b~ - b| <= |o' - fl(o')| + 3 eps (|b| + |o'|) (each rounding is a relative error of b - o',
// i.e. a shift of the plane, whatever the direction's size), so delta = 8 eps (R + |o'|), R the
// largest coordinate of any box below the seeds, covers it twice over. o' is the ray's point at
// the walk's start (keys are measured from there), so |o'| is of the model's size, not the eye's
// distance. Ties and order among keys closer than the stored boxes' padding change nothing the
// walk answers (the same leaves are intersected with the same double arithmetic).
#define CSG_NATIVE_WALK_BOXES
struct CsgWalkRay {
    __m128 o_lo;   // fl(o') + delta: a box's min planes are tested at b - delta
    __m128 o_hi;   // fl(o') - delta: its max planes at b + delta
    __m128 inv_d;  // the direction's inverse, w 0
    real base;     // t of o' on the ray
};
inline CsgWalkRay csg_walk_ray(vec3 o, vec3 d, vec3 inv_d, real base, real scale) {
    const real px = o.x + base * d.x, py = o.y + base * d.y, pz = o.z + base * d.z;
    const float fx = float(px), fy = float(py), fz = float(pz);
    const float m = std::fmax(std::fabs(fx), std::fmax(std::fabs(fy), std::fabs(fz)));
    const float delta = 8.0f * 1.1920929e-7f * (float(scale) + m) * (1.0f + 1e-6f) + 1e-30f;
    CsgWalkRay r;
    r.o_lo = _mm_set_ps(0.0f, fz + delta, fy + delta, fx + delta);
    r.o_hi = _mm_set_ps(0.0f, fz - delta, fy - delta, fx - delta);
    r.inv_d = _mm_set_ps(0.0f, float(inv_d.z), float(inv_d.y), float(inv_d.x));
    r.base = base;
    return r;
}
// The entry at or after tmin into the box grown by delta, never later than the double test's
// entry into the box itself (up to rounding far below the boxes' padding); CSG_INF for a miss.
inline real csg_walk_box_entry(const CsgWalkRay& r, const vec4& bmin, const vec4& bmax, real tmin) {
    const __m128 a = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(&bmin.x), r.o_lo), r.inv_d);
    const __m128 b = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(&bmax.x), r.o_hi), r.inv_d);
    const __m128 lo = _mm_min_ps(a, b);
    const __m128 hi = _mm_max_ps(a, b);
    // Lanes x, y, z (w is 0 * 0): the largest entry and the smallest exit.
    const __m128 lo_yx = _mm_shuffle_ps(lo, lo, _MM_SHUFFLE(3, 2, 0, 1));
    const __m128 lo_z = _mm_movehl_ps(lo, lo);
    const __m128 hi_yx = _mm_shuffle_ps(hi, hi, _MM_SHUFFLE(3, 2, 0, 1));
    const __m128 hi_z = _mm_movehl_ps(hi, hi);
    const float near_xyz = _mm_cvtss_f32(_mm_max_ss(_mm_max_ss(lo, lo_yx), lo_z));
    const float far_xyz = _mm_cvtss_f32(_mm_min_ss(_mm_min_ss(hi, hi_yx), hi_z));
    // tmin moved earlier by more than its rounding to float, so the interval is never cut short.
    const float t_rel = float(tmin - r.base);
    const float t_min = t_rel - std::fabs(t_rel) * 2.5e-7f;
    const float t_near = near_xyz > t_min ? near_xyz : t_min;
    return t_near <= far_xyz ? r.base + real(t_near) : 1e30;
}
#endif

}  // namespace csgray::kernel

// Parameter passing: GLSL has `inout`, C++ has references.
#define CSG_INOUT(T) T&
// Scene access: GLSL reads global shader storage buffers; C++ passes a view of the flat arrays.
#define CSG_CTX_PARAM const CsgSceneView &ctx,
#define CSG_CTX_ARG ctx,
#define CSG_NODE(i) ctx.nodes[i]
#define CSG_PRIM(i) ctx.prims[i]
#define CSG_PLANE(i) ctx.planes[i]
#define CSG_VERTEX(i) ctx.vertices[i]
#define CSG_TRIANGLE(i) ctx.triangles[i]
#define CSG_BVH(i) ctx.bvh[i]
#define CSG_OBJECT_NODE(i) ctx.object_nodes[i]
#define CSG_OBJECT(i) ctx.objects[i]
// The traversal stack: GLSL declares a fixed local array; the CPU reference sizes it per tree.
#define CSG_STACK_DECL CsgFrame *stack = ctx.stack
#define CSG_STACK_CAPACITY ctx.stack_capacity
// A rarely taken, large function kept out of its caller's loop (its registers and code would
// slow every step of the automaton); GLSL has no such hint.
// The traversal stack's frames, for the covered-stretch walk's chain (csg_traversal.glsl.h).
#define CSG_FRAME_NODE(i) ctx.stack[i].node
#define CSG_FRAME_STATE(i) ctx.stack[i].state
#define CSG_NOINLINE __attribute__((noinline))
#define CSG_ARRAY_BEGIN(T, N) {
#define CSG_ARRAY_END }
