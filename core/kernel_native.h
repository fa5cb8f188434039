// C++ forms of shared kernel functions (core/shared/*.glsl.h) where SSE gives the same answer
// in fewer instructions. Included by core/kernel.cpp only, ahead of the shared functions, which
// skip their own form where a CSG_NATIVE_* macro below is defined. GLSL, and C++ builds without
// SSE2, compile the shared forms.
#pragma once
#include <cmath>

#include "core/flat_scene.h"  // the kernel's layout and shims

#if defined(__SSE2__)
#include <emmintrin.h>  // SSE and SSE2

namespace csgray::kernel {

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
    return t_near <= t_far ? t_near : CSG_INF;
}

// The covered-stretch walk's box test (csg_cover_walk.glsl.h), in float, one box per SSE
// register: a third of the double test's instructions. The walk's answer depends on a box only
// through whether the leaves below it can cross the ray after `tmin` and how early
// (docs/traversal.md, "The C++ walk's own forms"), so a test that sees each box a little larger
// is exact for it: every box is grown by delta in every axis (folded into the origin, below),
// and delta bounds the float rounding, so the float interval contains the double one.
// Why that bound holds: t' = fl(fl(b - p) * fl(inv)), p = fl(fl(o') -+ delta), is the exact t of
// a plane b~ with |b~ - (b -+ delta)| <= 2 eps |o'| + 3 eps (|b| + |o'| + delta) (each rounding
// is a relative error of b - p, that is a shift of the plane, whatever the direction's size;
// rounding o' and p add one eps |o'| each), so delta = 8 eps (R + |o'|), R the largest
// coordinate of any node's box (CsgSceneView::walk_scale), covers it. o' is the ray's point at
// the walk's start (keys are measured from there), so |o'| is of the model's size, not the eye's
// distance. Ties and order among keys closer than the stored boxes' padding
// change nothing the walk answers (the same leaves are intersected with the same double arithmetic).
#define CSG_NATIVE_WALK_BOXES
struct CsgWalkRay {
    __m128 o_lo;   // fl(o') + delta: a box's min planes are tested at b - delta
    __m128 o_hi;   // fl(o') - delta: its max planes at b + delta
    __m128 inv_d;  // the direction's inverse, w 0
    // The same, each axis in all four lanes, for four boxes at once (CsgWalkNode4).
    __m128 lo_x, lo_y, lo_z, hi_x, hi_y, hi_z, inv_x, inv_y, inv_z;
    real base;     // t of o' on the ray
};
inline CsgWalkRay csg_walk_ray(const CsgSceneView& ctx, vec3 o, vec3 d, vec3 inv_d, real base) {
    const real scale = ctx.walk_scale;
    const real px = o.x + base * d.x, py = o.y + base * d.y, pz = o.z + base * d.z;
    const float fx = float(px), fy = float(py), fz = float(pz);
    const float ax = std::fabs(fx), ay = std::fabs(fy), az = std::fabs(fz);
    const float m = ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);
    const float delta = 8.0f * 1.1920929e-7f * (float(scale) + m) * (1.0f + 1e-6f) + 1e-30f;
    CsgWalkRay r;
    r.o_lo = _mm_set_ps(0.0f, fz + delta, fy + delta, fx + delta);
    r.o_hi = _mm_set_ps(0.0f, fz - delta, fy - delta, fx - delta);
    r.inv_d = _mm_set_ps(0.0f, float(inv_d.z), float(inv_d.y), float(inv_d.x));
    r.lo_x = _mm_set1_ps(fx + delta), r.lo_y = _mm_set1_ps(fy + delta), r.lo_z = _mm_set1_ps(fz + delta);
    r.hi_x = _mm_set1_ps(fx - delta), r.hi_y = _mm_set1_ps(fy - delta), r.hi_z = _mm_set1_ps(fz - delta);
    r.inv_x = _mm_set1_ps(float(inv_d.x)), r.inv_y = _mm_set1_ps(float(inv_d.y)), r.inv_z = _mm_set1_ps(float(inv_d.z));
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
    return t_near <= far_xyz ? r.base + real(t_near) : CSG_INF;
}

// csg_walk_box_entry on the four boxes of a CsgWalkNode4 at once (the same arithmetic lane by
// lane): a bit per child whose box the ray meets at or after tmin, its entry in keys.
inline uint csg_walk_box_entry4(const CsgWalkRay& r, const CsgWalkNode4& w, real tmin, real keys[4]) {
    const __m128 ax = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(w.min_x), r.lo_x), r.inv_x);
    const __m128 bx = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(w.max_x), r.hi_x), r.inv_x);
    const __m128 ay = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(w.min_y), r.lo_y), r.inv_y);
    const __m128 by = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(w.max_y), r.hi_y), r.inv_y);
    const __m128 az = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(w.min_z), r.lo_z), r.inv_z);
    const __m128 bz = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(w.max_z), r.hi_z), r.inv_z);
    const float t_rel = float(tmin - r.base);
    const __m128 t_min = _mm_set1_ps(t_rel - std::fabs(t_rel) * 2.5e-7f);
    const __m128 t_near = _mm_max_ps(_mm_max_ps(_mm_min_ps(ax, bx), _mm_min_ps(ay, by)), _mm_max_ps(_mm_min_ps(az, bz), t_min));
    const __m128 t_far = _mm_min_ps(_mm_min_ps(_mm_max_ps(ax, bx), _mm_max_ps(ay, by)), _mm_max_ps(az, bz));
    const uint hit = uint(_mm_movemask_ps(_mm_cmple_ps(t_near, t_far))) & ((1u << w.count) - 1u);
    // Both halves to double at once; lanes not hit are never read.
    const __m128d base = _mm_set1_pd(r.base);
    _mm_storeu_pd(keys, _mm_add_pd(base, _mm_cvtps_pd(t_near)));
    _mm_storeu_pd(keys + 2, _mm_add_pd(base, _mm_cvtps_pd(_mm_movehl_ps(t_near, t_near))));
    return hit;
}

// A union's CsgWalkNode4 expanded by the walk: its children whose boxes the ray meets at or
// after lo, as items (CsgWalkNode4::child holds them ready, less the BELOW bit) and keys.
inline uint csg_walk_expand4(const CsgWalkRay& r, const CsgWalkNode4& w, real lo, uint below, real pk[4], uint pi[4]) {
    real keys[4];
    uint n = 0;
    for (uint hit = csg_walk_box_entry4(r, w, lo, keys); hit != 0u; hit &= hit - 1u) {
        const uint j = uint(__builtin_ctz(hit));
        pk[n] = keys[j];
        pi[n] = w.child[j] | below;
        ++n;
    }
    return n;
}

}  // namespace csgray::kernel

#endif
