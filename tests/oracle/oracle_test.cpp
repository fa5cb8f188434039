// The oracle against answers worked out by hand. Scenes are built directly as FlatScene arrays,
// so these tests depend on nothing but the layout and the oracle itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/tree.h"
#include "oracle/oracle.h"
#include "oracle/oracle_renderer.h"

namespace csgray {
namespace {

constexpr double kTol = 1e-9;

// A CSG expression, emitted into pre-order nodes.
struct Expr {
    uint32_t kind = CSG_LEAF;
    uint32_t primitive = 0;
    std::vector<Expr> children;  // operations: exactly two
};

Expr leaf(uint32_t primitive) { return {CSG_LEAF, primitive, {}}; }
Expr op(uint32_t kind, Expr a, Expr b) { return {kind, 0, {std::move(a), std::move(b)}}; }
Expr unite(Expr a, Expr b) { return op(CSG_UNION, std::move(a), std::move(b)); }
Expr intersect(Expr a, Expr b) { return op(CSG_INTERSECTION, std::move(a), std::move(b)); }
Expr subtract(Expr a, Expr b) { return op(CSG_DIFFERENCE, std::move(a), std::move(b)); }

class SceneBuilder {
public:
    // `to_world` maps the primitive's local frame into the world; the scene stores its inverse.
    uint32_t add(uint32_t kind, const Affine& to_world, kernel::vec4 params = {}, kernel::uvec4 shape = {}) {
        kernel::CsgPrimitive p{};
        Affine inv = inverse(to_world);
        for (int i = 0; i < 3; ++i)
            p.world_to_local[i] = {float(inv.m[i][0]), float(inv.m[i][1]), float(inv.m[i][2]), float(inv.m[i][3])};
        p.params = params;
        p.info = {kind, uint32_t(scene.primitives.size()), 0, 0};
        p.shape = shape;
        scene.primitives.push_back(p);
        return uint32_t(scene.primitives.size() - 1);
    }
    uint32_t sphere(Vec3 c, double r) { return add(CSG_PRIM_SPHERE, Affine::translation(c) * Affine::scaling({r, r, r})); }
    uint32_t box(Vec3 lo, Vec3 size) { return add(CSG_PRIM_BOX, Affine::translation(lo) * Affine::scaling(size)); }
    uint32_t cone(double r0, double r1, const Affine& to_world = {}) {
        return add(CSG_PRIM_CONE, to_world, {float(r0), float(r1), 0, 0});
    }
    uint32_t convex(const std::vector<kernel::vec4>& planes, const Affine& to_world = {}) {
        uint32_t first = uint32_t(scene.planes.size());
        scene.planes.insert(scene.planes.end(), planes.begin(), planes.end());
        return add(CSG_PRIM_CONVEX, to_world, {}, {first, uint32_t(planes.size()), 0, 0});
    }
    // The unit cube [0,1]^3 as 12 counter-clockwise (seen from outside) triangles.
    uint32_t mesh_cube(const Affine& to_world = {}) {
        uint32_t base = uint32_t(scene.vertices.size());
        for (int i = 0; i < 8; ++i) scene.vertices.push_back({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1), 0});
        // Each face as a quad a b c d, counter-clockwise from outside.
        const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        uint32_t first = uint32_t(scene.triangles.size());
        for (const auto& q : quads) {
            scene.triangles.push_back({base + q[0], base + q[1], base + q[2], 0});
            scene.triangles.push_back({base + q[0], base + q[2], base + q[3], 0});
        }
        return add(CSG_PRIM_MESH, to_world, {}, {0, first, 12, 0});
    }
    FlatScene& build(const Expr& root) {
        scene.nodes.clear();
        emit(root);
        return scene;
    }

    FlatScene scene;

private:
    uint32_t emit(const Expr& e) {
        uint32_t index = uint32_t(scene.nodes.size());
        scene.nodes.push_back({});
        if (e.kind == CSG_LEAF) {
            scene.nodes[index].info = {CSG_LEAF, e.primitive, 0, 0};
        } else {
            uint32_t l = emit(e.children[0]);
            uint32_t r = emit(e.children[1]);
            scene.nodes[index].info = {e.kind, l, r, 0};
        }
        return index;
    }
};

RayHit trace(const FlatScene& s, Vec3 o, Vec3 d, double tmin = 0) { return oracle_trace(s, Ray{o, d, tmin}); }

void expect_hit(const RayHit& h, double t, Vec3 n, uint32_t primitive, double tol = kTol) {
    ASSERT_TRUE(h.hit()) << "expected a hit at t=" << t;
    EXPECT_NEAR(h.t, t, tol);
    EXPECT_NEAR(h.normal.x, n.x, tol);
    EXPECT_NEAR(h.normal.y, n.y, tol);
    EXPECT_NEAR(h.normal.z, n.z, tol);
    EXPECT_NEAR(length(h.normal), 1.0, tol);
    EXPECT_EQ(h.primitive, primitive);
}

void expect_miss(const RayHit& h) {
    EXPECT_FALSE(h.hit()) << "unexpected hit at t=" << h.t;
    EXPECT_EQ(h.t, kInfinity);
    EXPECT_EQ(h.primitive, kNoIndex);
    EXPECT_EQ(h.id, -1);
}

const double kS = 1 / std::sqrt(2.0);

TEST(Oracle, SphereFromOutsideHitsAtDistanceMinusRadius) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.sphere({0, 0, 0}, 1)));
    expect_hit(trace(s, {0, 0, -5}, {0, 0, 1}), 4, {0, 0, -1}, 0);
    // t counts multiples of the direction, which need not be unit length.
    expect_hit(trace(s, {0, 0, -5}, {0, 0, 2}), 2, {0, 0, -1}, 0);
    Vec3 o{3, 4, 12};  // |o| = 13
    expect_hit(trace(s, o, -o / 13), 12, o / 13, 0);
    EXPECT_EQ(trace(s, {0, 0, -5}, {0, 0, 1}).id, 0);
}

TEST(Oracle, SphereFromInsideExitsAtRadius) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.sphere({0, 0, 0}, 1)));
    expect_hit(trace(s, {0, 0, 0}, {1, 0, 0}), 1, {1, 0, 0}, 0);
    expect_hit(trace(s, {0, 0, 0.5}, {0, 0, -1}), 1.5, {0, 0, -1}, 0);
}

TEST(Oracle, SphereMissesAndTangentsAreMisses) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.sphere({0, 0, 0}, 1)));
    expect_miss(trace(s, {0, 2, -5}, {0, 0, 1}));
    expect_miss(trace(s, {0, 1, -5}, {0, 0, 1}));   // tangent: touches, never inside
    expect_miss(trace(s, {0, 0, -5}, {0, 0, -1}));  // sphere behind the origin
}

TEST(Oracle, BoxFacesFromEverySide) {
    SceneBuilder b;
    // [1,3] x [2,6] x [3,11]: sizes that are powers of two keep the stored float inverse exact.
    FlatScene& s = b.build(leaf(b.box({1, 2, 3}, {2, 4, 8})));
    Vec3 c{2, 4, 7};
    Vec3 half{1, 2, 4};
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            Vec3 dir;
            dir[axis] = -sign;  // travelling towards the face whose outward normal is sign * axis
            Vec3 o = c;
            o[axis] += sign * (half[axis] + 10);
            Vec3 n;
            n[axis] = sign;
            SCOPED_TRACE(testing::Message() << "axis " << axis << " sign " << sign);
            expect_hit(trace(s, o, dir), 10, n, 0);
            // And leaving through the same face from the centre.
            expect_hit(trace(s, c, -dir), half[axis], n, 0);
        }
    expect_miss(trace(s, {0, 4, 7}, {0, 1, 0}));  // parallel to the x faces, outside the slab
}

TEST(Oracle, ConeSideNormalAndApex) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.cone(1, 0)));  // apex at (0,0,1), 45 degree side
    // Along the axis from above: the apex (on the top cap plane) is the entry.
    expect_hit(trace(s, {0, 0, 3}, {0, 0, -1}), 2, {0, 0, 1}, 0);
    // Just off the axis from above: the side where r(z) = 0.25, i.e. z = 0.75.
    expect_hit(trace(s, {0.25, 0, 3}, {0, 0, -1}), 2.25, {kS, 0, kS}, 0);
    // Horizontally at mid height: r = 0.5.
    expect_hit(trace(s, {-5, 0, 0.5}, {1, 0, 0}), 4.5, {-kS, 0, kS}, 0);
    // Below: the bottom cap.
    expect_hit(trace(s, {0.5, 0.5, -2}, {0, 0, 1}), 2, {0, 0, -1}, 0);
    // Beside the apex, above the frustum's reach: the other nappe of the double cone is not solid.
    expect_miss(trace(s, {-5, 0, 1.5}, {1, 0, 0}));
    expect_hit(trace(s, {0.5, 0, 3}, {0, 0, -1}), 2.5, {kS, 0, kS}, 0);
}

TEST(Oracle, ConeApexAtTheBottom) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.cone(0, 1)));  // apex at the origin, opening upwards
    expect_hit(trace(s, {0, 0, -3}, {0, 0, 1}), 3, {0, 0, -1}, 0);
    expect_hit(trace(s, {0.5, 0, -3}, {0, 0, 1}), 3.5, {kS, 0, -kS}, 0);
    expect_hit(trace(s, {0, 0, 0.5}, {0, 0, 1}), 0.5, {0, 0, 1}, 0);  // out through the top cap
}

TEST(Oracle, ConeRaySteeperThanTheSurfaceCrossesBothNappes) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.cone(1, 0)));
    // x = 0.2 (z + 2): enters the bottom cap at x = 0.4, leaves the side where 0.2 z + 0.4 = 1 - z.
    expect_hit(trace(s, {0, 0, -2}, {0.2, 0, 1}), 2, {0, 0, -1}, 0);
    expect_hit(trace(s, {0.4, 0, 0}, {0.2, 0, 1}, 1e-12), 0.5, {kS, 0, kS}, 0);
    // Vertical from inside: leaves the side at z = 0.5.
    expect_hit(trace(s, {0.5, 0, 0.2}, {0, 0, 1}), 0.3, {kS, 0, kS}, 0);
    auto xs = oracle_crossings(s, Ray{{0, 0, -2}, {0.2, 0, 1}, -kInfinity});
    ASSERT_EQ(xs.size(), 2u);
    EXPECT_TRUE(xs[0].enter);
    EXPECT_FALSE(xs[1].enter);
    EXPECT_NEAR(xs[1].t, 2.5, kTol);
}

TEST(Oracle, CylinderRayAlongTheAxis) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.cone(1, 1)));
    expect_hit(trace(s, {0.5, 0, -1}, {0, 0, 1}), 1, {0, 0, -1}, 0);
    expect_miss(trace(s, {1.5, 0, -1}, {0, 0, 1}));
    expect_hit(trace(s, {-3, 0, 0.5}, {1, 0, 0}), 2, {-1, 0, 0}, 0);
}

TEST(Oracle, ConvexOctahedron) {
    // |x| + |y| + |z| <= 1, with deliberately unnormalised plane normals (2, offset 2).
    std::vector<kernel::vec4> planes;
    for (float sx : {-2.f, 2.f})
        for (float sy : {-2.f, 2.f})
            for (float sz : {-2.f, 2.f}) planes.push_back({sx, sy, sz, 2});
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.convex(planes)));
    const double r3 = 1 / std::sqrt(3.0);
    // x = 0.25, y = 0.125: the face x + y - z = 1 at z = -0.625.
    expect_hit(trace(s, {0.25, 0.125, -5}, {0, 0, 1}), 4.375, {r3, r3, -r3}, 0);
    expect_hit(trace(s, {0.25, 0.125, 0}, {0, 0, 1}), 0.625, {r3, r3, r3}, 0);
    expect_miss(trace(s, {0.6, 0.6, -5}, {0, 0, 1}));
    EXPECT_TRUE(oracle_inside(s, {0.3, -0.3, 0.3}));
    EXPECT_FALSE(oracle_inside(s, {0.4, -0.4, 0.4}));
}

TEST(Oracle, MeshCubeEqualsBox) {
    SceneBuilder mb, bb;
    Affine place = Affine::translation({0.5, -1, 2}) * Affine::scaling({2, 1, 0.5});
    FlatScene& mesh = mb.build(leaf(mb.mesh_cube(place)));
    FlatScene& box = bb.build(leaf(bb.add(CSG_PRIM_BOX, place)));
    Vec3 c = place.point({0.5, 0.5, 0.5});
    // Through a face diagonal (two triangles meet there), a cube edge, a cube vertex, from inside.
    struct Case { Vec3 o, d; double t; };
    std::vector<Case> cases = {
        {place.point({0.5, 0.5, -2}), {0, 0, 1}, 1},     // diagonal of the bottom face
        {place.point({-1, 0.5, -1}), place.vector({1, 0, 1}), 1},  // the edge y-axis-parallel at x=0,z=0
        {place.point({-1, -1, -1}), place.vector({1, 1, 1}), 1},   // the corner at the local origin
        {c, {1, 0.3, 0.2}, 1},                            // out through the local x = 1 face
    };
    for (const Case& k : cases) {
        RayHit hb = trace(box, k.o, k.d), hm = trace(mesh, k.o, k.d);
        ASSERT_TRUE(hb.hit());
        ASSERT_TRUE(hm.hit());
        EXPECT_NEAR(hb.t, k.t, kTol);
        EXPECT_NEAR(hm.t, k.t, kTol);
    }
    // A fan of rays from outside and inside: the same hits, and the same normals away from edges.
    uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) / double(1ull << 53);
    };
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
        Vec3 o = i % 2 ? c + Vec3{next() - 0.5, next() - 0.5, next() - 0.5} * 0.5
                       : Vec3{next() * 8 - 4, next() * 8 - 4, next() * 8 - 2};
        Vec3 target = c + Vec3{next() - 0.5, next() - 0.5, next() - 0.5} * 2.5;
        Ray ray{o, target - o, 0};
        RayHit hb = oracle_trace(box, ray), hm = oracle_trace(mesh, ray);
        SCOPED_TRACE(testing::Message() << "ray " << i);
        ASSERT_EQ(hb.hit(), hm.hit());
        if (!hb.hit()) continue;
        ++hits;
        EXPECT_NEAR(hb.t, hm.t, 1e-9 * std::fmax(1.0, hb.t));
        EXPECT_LT(length(hb.normal - hm.normal), 1e-6);
        EXPECT_EQ(oracle_inside(box, ray.origin), oracle_inside(mesh, ray.origin));
    }
    EXPECT_GT(hits, 150);
}

struct OracleTwoSpheres : testing::Test {
    // A at the origin, B at x = 1, both radius 1: they overlap on 0 <= x <= 1 along the x axis.
    SceneBuilder b;
    uint32_t a = b.sphere({0, 0, 0}, 1);
    uint32_t c = b.sphere({1, 0, 0}, 1);
};

TEST_F(OracleTwoSpheres, Union) {
    FlatScene& s = b.build(unite(leaf(a), leaf(c)));
    expect_hit(trace(s, {-5, 0, 0}, {1, 0, 0}), 4, {-1, 0, 0}, a);
    expect_hit(trace(s, {5, 0, 0}, {-1, 0, 0}), 3, {1, 0, 0}, c);
    // Inside both: the exit is the far side of B; A's own exit at x = 1 is inside B.
    expect_hit(trace(s, {0.5, 0, 0}, {1, 0, 0}), 1.5, {1, 0, 0}, c);
}

TEST_F(OracleTwoSpheres, Intersection) {
    FlatScene& s = b.build(intersect(leaf(a), leaf(c)));
    expect_hit(trace(s, {-5, 0, 0}, {1, 0, 0}), 5, {-1, 0, 0}, c);
    expect_hit(trace(s, {5, 0, 0}, {-1, 0, 0}), 4, {1, 0, 0}, a);
    expect_miss(trace(s, {-5, 0, 0}, {-1, 0, 0}));
}

TEST_F(OracleTwoSpheres, DifferenceCutterSurfaceFlipsNormal) {
    FlatScene& s = b.build(subtract(leaf(a), leaf(c)));  // A minus B: x in [-1, 0) on the axis
    expect_hit(trace(s, {-5, 0, 0}, {1, 0, 0}), 4, {-1, 0, 0}, a);
    // From the +x side the ray enters the solid where it leaves B, at x = 0. B's outward normal
    // there is -x; out of the solid is +x, against the ray.
    RayHit h = trace(s, {5, 0, 0}, {-1, 0, 0});
    expect_hit(h, 5, {1, 0, 0}, c);
    EXPECT_EQ(h.id, 1);
    // From inside the solid towards B: the exit is on B's surface, normal along the ray.
    expect_hit(trace(s, {-0.5, 0, 0}, {1, 0, 0}), 0.5, {1, 0, 0}, c);
}

TEST_F(OracleTwoSpheres, RayStartingInTheDifferencesHole) {
    FlatScene& s = b.build(subtract(leaf(a), leaf(c)));
    EXPECT_FALSE(oracle_inside(s, {0.5, 0, 0}));
    EXPECT_TRUE(oracle_inside(s, {-0.5, 0, 0}));
    expect_hit(trace(s, {0.5, 0, 0}, {-1, 0, 0}), 0.5, {1, 0, 0}, c);
    expect_miss(trace(s, {0.5, 0, 0}, {1, 0, 0}));  // leaves A, then B: never in the solid
}

TEST(Oracle, TminExcludesEarlierHits) {
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.sphere({0, 0, 0}, 1)));
    expect_hit(trace(s, {0, 0, -5}, {0, 0, 1}, 4.5), 6, {0, 0, 1}, 0);
    expect_miss(trace(s, {0, 0, -5}, {0, 0, 1}, 6));
    // A crossing at exactly tmin has happened already: the ray starts inside.
    expect_hit(trace(s, {0, 0, -5}, {0, 0, 1}, 4), 6, {0, 0, 1}, 0);
    // Negative tmin reaches behind the origin.
    expect_hit(trace(s, {0, 0, 5}, {0, 0, 1}, -10), -6, {0, 0, -1}, 0);
    auto xs = oracle_crossings(s, Ray{{0, 0, -5}, {0, 0, 1}, 4.5});
    ASSERT_EQ(xs.size(), 1u);
    EXPECT_NEAR(xs[0].t, 6, kTol);
    EXPECT_FALSE(xs[0].enter);
}

TEST(Oracle, EmptySceneMissesEverything) {
    FlatScene s;
    expect_miss(trace(s, {0, 0, 0}, {1, 0, 0}));
    EXPECT_FALSE(oracle_inside(s, {0, 0, 0}));
    EXPECT_TRUE(oracle_crossings(s, Ray{{0, 0, 0}, {1, 0, 0}, 0}).empty());
    OracleRenderer r(s);
    std::vector<Ray> rays(3, Ray{{0, 0, -5}, {0, 0, 1}, 0});
    std::vector<RayHit> hits(3);
    hits[1].t = 1, hits[1].primitive = 0;
    TraceStats stats;
    EXPECT_TRUE(r.trace(rays, hits, stats).ok);
    for (const RayHit& h : hits) expect_miss(h);
    EXPECT_EQ(stats.rays, 3u);
}

TEST(Oracle, NonUniformScaleAndRotationUseWorldT) {
    // Ellipsoid: semi-axes (2, 1, 0.5) locally, rotated 90 degrees about z, moved to (1, 2, 3).
    // World semi-axes: 1 along x, 2 along y, 0.5 along z. Every matrix entry is exact in float.
    Affine rot;
    rot.m = {{{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}}};
    Affine scale = Affine::scaling({2, 1, 0.5});
    Vec3 c{1, 2, 3};
    Affine place = Affine::translation(c) * rot * scale;
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.add(CSG_PRIM_SPHERE, place)));
    expect_hit(trace(s, c + Vec3{-5, 0, 0}, {1, 0, 0}), 4, {-1, 0, 0}, 0);
    expect_hit(trace(s, c + Vec3{0, -5, 0}, {0, 1, 0}), 3, {0, -1, 0}, 0);
    expect_hit(trace(s, c + Vec3{0, 0, -5}, {0, 0, 2}), 2.25, {0, 0, -1}, 0);
    // Off-axis: local unit point u = (0.6, 0.8, 0) maps to p = c + R S u; the world normal is
    // R S^-1 u, not R S u (what a wrong normal transform would give).
    Vec3 p = place.point({0.6, 0.8, 0});
    Vec3 n = normalize(rot.vector({0.3, 0.8, 0}));
    expect_hit(trace(s, p + n * 5, -n), 5, n, 0);
    expect_hit(trace(s, c, p - c), 1, n, 0);  // from the centre, exactly to p
    EXPECT_TRUE(oracle_inside(s, c + Vec3{0, 1.9, 0}));
    EXPECT_FALSE(oracle_inside(s, c + Vec3{1.1, 0, 0}));
}

TEST(Oracle, GeneralRotationOfABox) {
    // A unit cube rotated 30 degrees about z then 40 about x: floats round the stored matrix, so
    // the tolerance is float-sized.
    auto rz = [](double a) {
        Affine r;
        r.m = {{{std::cos(a), -std::sin(a), 0, 0}, {std::sin(a), std::cos(a), 0, 0}, {0, 0, 1, 0}}};
        return r;
    };
    auto rx = [](double a) {
        Affine r;
        r.m = {{{1, 0, 0, 0}, {0, std::cos(a), -std::sin(a), 0}, {0, std::sin(a), std::cos(a), 0}}};
        return r;
    };
    Affine place = Affine::translation({0.2, -0.3, 0.4}) * rx(0.7) * rz(0.5) * Affine::scaling({1, 3, 0.5});
    SceneBuilder b;
    FlatScene& s = b.build(leaf(b.add(CSG_PRIM_BOX, place)));
    // Aim at the centre of the local z = 0 face from outside along its world normal.
    Vec3 face = place.point({0.5, 0.5, 0});
    Affine inv = inverse(place);
    Vec3 n = normalize(Vec3{-inv.m[2][0], -inv.m[2][1], -inv.m[2][2]});  // outward: local -z
    expect_hit(trace(s, face + n * 7, -n * 0.5), 14, n, 0, 1e-5);
}

TEST(Oracle, UnionOfBoxesSharingAFaceHasNoInnerWall) {
    SceneBuilder b;
    uint32_t a = b.box({0, 0, 0}, {1, 1, 1});
    uint32_t c = b.box({1, 0, 0}, {1, 1, 1});
    FlatScene& s = b.build(unite(leaf(a), leaf(c)));
    expect_hit(trace(s, {0.5, 0.5, 0.5}, {1, 0, 0}), 1.5, {1, 0, 0}, c);
    expect_hit(trace(s, {-5, 0.5, 0.5}, {1, 0, 0}), 5, {-1, 0, 0}, a);
    expect_hit(trace(s, {7, 0.5, 0.5}, {-1, 0, 0}), 5, {1, 0, 0}, c);
}

TEST(Oracle, IntersectionEnteredByBothAtOnceReportsANecessaryPrimitive) {
    SceneBuilder b;
    uint32_t a = b.box({0, 0, 0}, {1, 1, 1});
    uint32_t c = b.box({0, 0, 0}, {2, 1, 1});
    FlatScene& s = b.build(intersect(leaf(c), leaf(a)));
    RayHit h = trace(s, {-5, 0.5, 0.5}, {1, 0, 0});
    expect_hit(h, 5, {-1, 0, 0}, a);  // lowest index among the two that are each necessary
    expect_hit(trace(s, {0.5, 0.5, 0.5}, {1, 0, 0}), 0.5, {1, 0, 0}, a);
}

TEST(Oracle, LeafIdIsThePrimitivesInfoY) {
    SceneBuilder b;
    uint32_t p = b.sphere({0, 0, 0}, 1);
    b.scene.primitives[p].info.y = 7;
    FlatScene& s = b.build(leaf(p));
    EXPECT_EQ(trace(s, {0, 0, -5}, {0, 0, 1}).id, 7);
}

TEST(Oracle, DeepChainNeedsNoRecursion) {
    // ((s0 - s1) - s2) - ... : a left-deep chain, spheres spaced along y so the ray meets s0 only.
    SceneBuilder b;
    const int n = 3000;
    for (int i = 0; i < n; ++i) b.sphere({0, 3.0 * i, 0}, 1);
    // Emit pre-order by hand, iteratively: node k is the difference of node k+1 (or the leaf s0)
    // and leaf s_{n-1-k}.
    FlatScene& s = b.scene;
    for (int k = 0; k < n - 1; ++k) {
        uint32_t self = uint32_t(s.nodes.size());
        s.nodes.push_back({});
        s.nodes[self].info = {CSG_DIFFERENCE, self + 1, 0, 0};
    }
    // Left children are the next node; the innermost left is leaf s0; right leaves follow.
    s.nodes.push_back({});
    s.nodes.back().info = {CSG_LEAF, 0, 0, 0};
    for (int k = n - 2; k >= 0; --k) {
        s.nodes[k].info.z = uint32_t(s.nodes.size());
        s.nodes.push_back({});
        s.nodes.back().info = {CSG_LEAF, uint32_t(n - 1 - k), 0, 0};
    }
    expect_hit(trace(s, {0, 0, -5}, {0, 0, 1}), 4, {0, 0, -1}, 0);
    expect_miss(trace(s, {0, 3, -5}, {0, 0, 1}));
    EXPECT_TRUE(oracle_inside(s, {0, 0, 0}));
    EXPECT_FALSE(oracle_inside(s, {0, 6, 0}));
}

TEST(Oracle, RendererMatchesPerRayTraceInParallel) {
    SceneBuilder b;
    uint32_t a = b.sphere({0, 0, 0}, 1);
    uint32_t c = b.box({0, -0.5, -0.5}, {2, 1, 1});
    FlatScene& s = b.build(subtract(leaf(a), leaf(c)));
    std::vector<Ray> rays;
    for (int i = 0; i < 1000; ++i) {
        double u = (i % 40) / 20.0 - 1, v = (i / 40) / 12.5 - 1;
        rays.push_back({{u * 1.5, v * 1.5, -4}, {0.1, 0.05, 1}, 0});
    }
    for (int threads : {0, 2}) {
        OracleRenderer r(s, RendererOptions{threads, 0});
        EXPECT_EQ(r.name(), "oracle");
        std::vector<RayHit> hits(rays.size());
        TraceStats stats;
        EXPECT_TRUE(r.trace(rays, hits, stats).ok);
        EXPECT_EQ(stats.rays, rays.size());
        EXPECT_GE(stats.seconds, 0);
        EXPECT_EQ(stats.max_depth, 0u);
        int hit_count = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            RayHit want = oracle_trace(s, rays[i]);
            ASSERT_EQ(hits[i].hit(), want.hit()) << i;
            hit_count += want.hit();
            if (want.hit()) {
                EXPECT_EQ(hits[i].t, want.t);
                EXPECT_EQ(hits[i].primitive, want.primitive);
            }
        }
        EXPECT_GT(hit_count, 100);
    }
}

TEST(Oracle, InsideAgreesWithTraceParity) {
    // Walking a ray through a union/difference mix, membership at midpoints between reported
    // hits alternates, and matches oracle_inside.
    SceneBuilder b;
    uint32_t s0 = b.sphere({0, 0, 0}, 1);
    uint32_t s1 = b.sphere({1.5, 0, 0}, 1);
    uint32_t bx = b.box({-0.25, -2, -2}, {0.5, 4, 4});
    uint32_t cn = b.cone(1, 0.5, Affine::translation({3, 0, -0.5}));
    FlatScene& s = b.build(unite(subtract(unite(leaf(s0), leaf(s1)), leaf(bx)), leaf(cn)));
    Vec3 o{-4, 0.1, 0.05}, d{1, 0.01, 0};
    double t = 0;
    bool inside = oracle_inside(s, o);
    int changes = 0;
    for (int guard = 0; guard < 100; ++guard) {
        RayHit h = oracle_trace(s, Ray{o, d, t});
        if (!h.hit()) break;
        // The normal points out of the solid: against the ray on entry, along it on exit.
        EXPECT_EQ(dot(h.normal, d) < 0, !inside) << "at t=" << h.t;
        Vec3 after = o + d * (h.t + 1e-7);
        inside = !inside;
        EXPECT_EQ(oracle_inside(s, after), inside) << "at t=" << h.t;
        t = h.t;
        ++changes;
    }
    EXPECT_FALSE(inside);
    // s0 [-1,-0.25) (0.25, ...] s1 to 2.5, the cone [2.5.., ...]: enter, exit, enter, exit(or
    // into the cone), ... at least the two pieces around the box cut.
    EXPECT_GE(changes, 4);
}

// Two independent halves of the oracle checked against each other on random scenes: the hits
// oracle_trace reports must be exactly where point membership (oracle_inside, by each kind's
// inequalities and mesh parity) changes between consecutive surface crossings.
TEST(Oracle, RandomScenesHitsAreExactlyTheMembershipChanges) {
    uint64_t state = 99;
    auto rnd = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) / double(1ull << 53);
    };
    auto random_place = [&] {
        // A random rotation from a normalised quaternion, a non-uniform scale, a shift.
        double q[4];
        double len = 0;
        for (double& v : q) v = rnd() * 2 - 1, len += v * v;
        len = std::sqrt(len);
        double w = q[0] / len, x = q[1] / len, y = q[2] / len, z = q[3] / len;
        Affine r;
        r.m = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0},
                {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0},
                {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0}}};
        Vec3 sc{0.4 + rnd(), 0.4 + rnd(), 0.4 + rnd()};
        Vec3 t{rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1};
        return Affine::translation(t) * r * Affine::scaling(sc) * Affine::translation({-0.5, -0.5, -0.5});
    };
    std::vector<kernel::vec4> octahedron;
    for (float sx : {-1.f, 1.f})
        for (float sy : {-1.f, 1.f})
            for (float sz : {-1.f, 1.f}) octahedron.push_back({sx, sy, sz, 0.5f});
    int checked_rays = 0, total_hits = 0, kinds_hit[5] = {};
    for (int scene_index = 0; scene_index < 150; ++scene_index) {
        SceneBuilder b;
        std::vector<Expr> parts;
        int leaves = 2 + int(rnd() * 5);
        for (int i = 0; i < leaves; ++i) {
            Affine place = random_place();
            switch (int(rnd() * 5)) {
                case 0: parts.push_back(leaf(b.add(CSG_PRIM_BOX, place))); break;
                case 1: parts.push_back(leaf(b.add(CSG_PRIM_SPHERE, place))); break;
                case 2: {
                    double r0 = rnd() < 0.3 ? 0 : rnd(), r1 = rnd() < 0.5 ? 1 : rnd();
                    if (rnd() < 0.5) std::swap(r0, r1);
                    parts.push_back(leaf(b.cone(r0, r1, place)));
                    break;
                }
                case 3: parts.push_back(leaf(b.convex(octahedron, place))); break;
                default: parts.push_back(leaf(b.mesh_cube(place))); break;
            }
        }
        while (parts.size() > 1) {
            Expr r = std::move(parts.back());
            parts.pop_back();
            size_t at = size_t(rnd() * parts.size());
            uint32_t kind = uint32_t(rnd() * 3);
            parts[at] = rnd() < 0.5 ? op(kind, std::move(parts[at]), std::move(r)) : op(kind, std::move(r), std::move(parts[at]));
        }
        FlatScene& s = b.build(parts[0]);

        for (int ray_index = 0; ray_index < 60; ++ray_index) {
            Vec3 o{rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4};
            if (ray_index % 3 == 0) o = o * 0.2;  // often from inside
            Vec3 target{rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1};
            Vec3 d = target - o;
            std::vector<Crossing> xs = oracle_crossings(s, Ray{o, d, 0});
            std::vector<double> times;
            for (const Crossing& c : xs)
                if (times.empty() || !same_crossing_time(times.back(), c.t)) times.push_back(c.t);
            bool tiny_gap = !times.empty() && times.front() < 1e-6;
            for (size_t i = 1; i < times.size(); ++i) tiny_gap |= times[i] - times[i - 1] < 1e-6;
            if (tiny_gap) continue;  // a midpoint that close to a surface proves nothing
            std::vector<double> expected;
            bool before = oracle_inside(s, o + d * (times.empty() ? 1.0 : times.front() / 2));
            for (size_t i = 0; i < times.size(); ++i) {
                double after_t = i + 1 < times.size() ? (times[i] + times[i + 1]) / 2 : times[i] + 1;
                bool after = oracle_inside(s, o + d * after_t);
                if (after != before) expected.push_back(times[i]);
                before = after;
            }
            ASSERT_FALSE(before) << "bounded solids: every ray ends outside";
            std::vector<double> got;
            double tmin = 0;
            bool inside = oracle_inside(s, o + d * (times.empty() ? 1.0 : times.front() / 2));
            for (RayHit h = oracle_trace(s, Ray{o, d, tmin}); h.hit() && got.size() < 100;
                 h = oracle_trace(s, Ray{o, d, tmin})) {
                got.push_back(h.t);
                // Out of the solid: against the ray on the way in, along it on the way out.
                EXPECT_EQ(dot(h.normal, d) < 0, !inside) << "scene " << scene_index << " ray " << ray_index;
                EXPECT_NEAR(length(h.normal), 1, 1e-9);
                EXPECT_EQ(h.id, int32_t(s.primitives[h.primitive].info.y));
                ++kinds_hit[s.primitives[h.primitive].info.x];
                inside = !inside;
                tmin = h.t;
            }
            ASSERT_EQ(got.size(), expected.size()) << "scene " << scene_index << " ray " << ray_index;
            for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-12 * std::fmax(1.0, got[i]));
            ++checked_rays;
            total_hits += int(got.size());
        }
    }
    EXPECT_GT(checked_rays, 8000);
    EXPECT_GT(total_hits, 2000);
    for (int k = 0; k < 5; ++k) EXPECT_GT(kinds_hit[k], 100) << "primitive kind " << k;
}

}  // namespace
}  // namespace csgray
