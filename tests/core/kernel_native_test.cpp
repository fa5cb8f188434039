// The C++ kernel's SSE box tests (core/kernel_native.h) against the scalar slab test written out
// here: the double test must give the same bits, and the covered-stretch walk's float test must
// never see a box later than the double test does, nor miss one it hits (its outward margin),
// whatever the ray's distance from the box. Fixed seeds; random boxes, rays and tmins, including
// axis-parallel directions (the safe inverse's 1e30) and eyes far from the model.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/kernel.h"
#include "core/kernel_native.h"

#if defined(CSG_NATIVE_WALK_BOXES)
namespace csgray::kernel {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// The shared kernel's csg_box_entry, scalar, as csg_primitives.glsl.h writes it.
double scalar_entry(const vec4& bmin, const vec4& bmax, vec3 o, vec3 inv, double tmin) {
    auto mn = [](double a, double b) { return a < b ? a : b; };
    auto mx = [](double a, double b) { return a > b ? a : b; };
    double ax = (double(bmin.x) - o.x) * inv.x, bx = (double(bmax.x) - o.x) * inv.x;
    double ay = (double(bmin.y) - o.y) * inv.y, by = (double(bmax.y) - o.y) * inv.y;
    double az = (double(bmin.z) - o.z) * inv.z, bz = (double(bmax.z) - o.z) * inv.z;
    double t_near = mx(mx(mn(ax, bx), mn(ay, by)), mx(mn(az, bz), tmin));
    double t_far = mn(mn(mx(ax, bx), mx(ay, by)), mx(az, bz));
    return t_near <= t_far ? t_near : CSG_INF;
}

vec3 safe_inverse(vec3 d) {
    auto inv = [](double a) { return 1.0 / (std::fabs(a) > 1e-30 ? a : (a >= 0.0 ? 1e-30 : -1e-30)); };
    return {inv(d.x), inv(d.y), inv(d.z)};
}

struct Case {
    vec4 bmin, bmax;
    vec3 o, d, inv;
    double tmin = 0, base = 0;
};

// A box of size 0.01..10 somewhere within `reach` of the origin, a ray from up to `eye` away
// aimed near it (one in four axis-parallel on some axis), a walk start and tmin along it.
Case random_case(std::mt19937_64& rng, double reach, double eye) {
    Case c;
    double size = std::pow(10.0, uniform(rng, -2, 1));
    vec3 lo{uniform(rng, -reach, reach), uniform(rng, -reach, reach), uniform(rng, -reach, reach)};
    c.bmin = {float(lo.x), float(lo.y), float(lo.z), 0};
    c.bmax = {float(lo.x + size * uniform(rng, 0.1, 1)), float(lo.y + size * uniform(rng, 0.1, 1)),
              float(lo.z + size * uniform(rng, 0.1, 1)), 0};
    // Three rays in four aimed inside the box, the others near it.
    double m = uniform(rng, 0, 1) < 0.75 ? 0.0 : size;
    vec3 aim{uniform(rng, c.bmin.x - m, c.bmax.x + m), uniform(rng, c.bmin.y - m, c.bmax.y + m),
             uniform(rng, c.bmin.z - m, c.bmax.z + m)};
    vec3 dir = normalize(vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)));
    int flat = int(uniform(rng, 0, 8));
    if (flat == 0) dir.x = 0;
    if (flat == 1) dir.y = 0;
    if (flat == 2) dir.z = 0;
    if (flat == 3) dir = vec3(0, 0, dir.z >= 0 ? 1 : -1);
    double back = std::pow(10.0, uniform(rng, 0, std::log10(eye)));
    c.o = aim - dir * back;
    c.d = dir * uniform(rng, 0.5, 2);  // t in units of |d|, not always 1
    c.inv = safe_inverse(c.d);
    double len = back / length(c.d);
    c.base = uniform(rng, 0, 1) * len;
    c.tmin = c.base + uniform(rng, -0.3, 0.05) * len;
    return c;
}

TEST(KernelNative, SseBoxEntryHasTheScalarBits) {
    std::mt19937_64 rng(22);
    for (int i = 0; i < 200000; ++i) {
        Case c = random_case(rng, 100, 1e4);
        double a = csg_box_entry(c.bmin, c.bmax, c.o, c.inv, c.tmin);
        double b = scalar_entry(c.bmin, c.bmax, c.o, c.inv, c.tmin);
        ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "case " << i << ": " << a << " vs " << b;
    }
}

// walk_scale as TraceContext computes it: the largest coordinate of any box (here the one box).
CsgSceneView view_for(const Case& c) {
    CsgSceneView v;
    for (float x : {c.bmin.x, c.bmin.y, c.bmin.z, c.bmax.x, c.bmax.y, c.bmax.z}) v.walk_scale = std::max(v.walk_scale, double(std::fabs(x)));
    return v;
}

TEST(KernelNative, WalkBoxEntryNeverLaterThanTheDoubleTest) {
    std::mt19937_64 rng(2222);
    int hits = 0, grazes = 0;
    for (int i = 0; i < 400000; ++i) {
        Case c = random_case(rng, i % 2 ? 1e3 : 10, i % 3 ? 1e5 : 50);
        // Often the ray just grazes the box or starts at its face: shift it onto a face plane.
        if (i % 4 == 0) {
            double e = scalar_entry(c.bmin, c.bmax, c.o, c.inv, -CSG_INF);
            if (e < CSG_INF) c.tmin = e, c.base = e * (1 - 1e-9), ++grazes;
        }
        double exact = scalar_entry(c.bmin, c.bmax, c.o, c.inv, c.tmin);
        CsgWalkRay r = csg_walk_ray(view_for(c), c.o, c.d, c.inv, c.base);
        double walk = csg_walk_box_entry(r, c.bmin, c.bmax, c.tmin);
        if (exact >= CSG_INF) continue;
        ++hits;
        ASSERT_LT(walk, CSG_INF) << "case " << i << ": the float test misses a box the double test enters at " << exact;
        ASSERT_LE(walk, exact + 1e-12 * (std::fabs(exact) + 1)) << "case " << i;
        // Four boxes at once, this one in each lane in turn, agree with the one-box test.
        CsgWalkNode4 w{};
        w.count = 4;
        for (int j = 0; j < 4; ++j) {
            w.min_x[j] = c.bmin.x, w.min_y[j] = c.bmin.y, w.min_z[j] = c.bmin.z;
            w.max_x[j] = c.bmax.x, w.max_y[j] = c.bmax.y, w.max_z[j] = c.bmax.z;
        }
        double keys[4];
        uint lanes = csg_walk_box_entry4(r, w, c.tmin, keys);
        ASSERT_EQ(lanes, 15u) << "case " << i;
        for (int j = 0; j < 4; ++j) ASSERT_EQ(keys[j], walk) << "case " << i;
    }
    EXPECT_GT(hits, 150000);
    EXPECT_GT(grazes, 50000);
}

TEST(KernelNative, WalkBoxEntryReportsOnlyTheLanesInUse) {
    std::mt19937_64 rng(7);
    Case c = random_case(rng, 10, 50);
    c.tmin = c.base = 0;
    c.o = vec3(double(c.bmin.x) - 5, double(c.bmin.y + c.bmax.y) / 2, double(c.bmin.z + c.bmax.z) / 2);
    c.d = vec3(1, 0, 0);
    c.inv = safe_inverse(c.d);
    CsgWalkNode4 w{};
    for (int j = 0; j < 4; ++j) {
        w.min_x[j] = c.bmin.x, w.min_y[j] = c.bmin.y, w.min_z[j] = c.bmin.z;
        w.max_x[j] = c.bmax.x, w.max_y[j] = c.bmax.y, w.max_z[j] = c.bmax.z;
    }
    double keys[4];
    CsgWalkRay r = csg_walk_ray(view_for(c), c.o, c.d, c.inv, c.base);
    for (uint n = 0; n <= 4; ++n) {
        w.count = n;
        EXPECT_EQ(csg_walk_box_entry4(r, w, 0.0, keys), (1u << n) - 1u);
    }
}

}  // namespace
}  // namespace csgray::kernel
#endif
