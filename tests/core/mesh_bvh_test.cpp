// The mesh BVH with split triangles (core/mesh_bvh.h): the pieces cover their triangle, every
// triangle stays reachable, and the kernel's first crossing through the BVH is the one a scan of
// every triangle finds; on CSG trees of such meshes it agrees with the all-crossings oracle.
// Heightmaps with a fan-triangulated bottom, as OpenSCAD's surface() makes them, are the case
// the splitting is for. Fixed seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include "core/flatten.h"
#include "core/kernel.h"
#include "core/mesh_bvh.h"
#include "cpu_reference/embree_renderer.h"
#include "oracle/oracle_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using Rng = std::mt19937_64;

// A closed heightmap over [0, n]^2: top z in [1, 1 + relief] per grid point, two triangles a
// cell, vertical sides, and a bottom at z = 0 fanned from one corner or from its centre (both
// long slivers, the corner's all meeting at one point).
TriangleMesh heightmap(Rng& rng, int n, double relief, bool corner_fan) {
    TriangleMesh m;
    auto top = [&](int i, int j) { return uint32_t(i * (n + 1) + j); };
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) m.vertices.push_back({double(i), double(j), 1 + test::uniform(rng, 0, relief)});
    const uint32_t base = uint32_t(m.vertices.size());
    // The boundary counter-clockwise seen from above, at the top and at z = 0.
    std::vector<std::pair<int, int>> ring;
    for (int i = 0; i < n; ++i) ring.push_back({i, 0});
    for (int j = 0; j < n; ++j) ring.push_back({n, j});
    for (int i = n; i > 0; --i) ring.push_back({i, n});
    for (int j = n; j > 0; --j) ring.push_back({0, j});
    for (auto [i, j] : ring) m.vertices.push_back({double(i), double(j), 0});
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            m.triangles.push_back({top(i, j), top(i + 1, j), top(i + 1, j + 1)});
            m.triangles.push_back({top(i, j), top(i + 1, j + 1), top(i, j + 1)});
        }
    const uint32_t r = uint32_t(ring.size());
    for (uint32_t k = 0; k < r; ++k) {
        uint32_t k2 = (k + 1) % r;
        uint32_t a = top(ring[k].first, ring[k].second), b = top(ring[k2].first, ring[k2].second);
        m.triangles.push_back({base + k, base + k2, b});
        m.triangles.push_back({base + k, b, a});
    }
    if (corner_fan) {
        // From ring[0] = (0, 0): only the segments on the two far edges make triangles.
        for (uint32_t k = uint32_t(n); k < uint32_t(3 * n); ++k) m.triangles.push_back({base, base + k + 1, base + k});
    } else {
        uint32_t c = uint32_t(m.vertices.size());
        m.vertices.push_back({n / 2.0, n / 2.0, 0});
        for (uint32_t k = 0; k < r; ++k) m.triangles.push_back({c, base + (k + 1) % r, base + k});
    }
    return m;
}

// Moller-Trumbore over every triangle of the float mesh the tracers see, the least (t, index)
// strictly after tmin: what the BVH walk must find, bit for bit.
struct ScanHit {
    double t = INFINITY;
    uint32_t face = kNoIndex;
};
ScanHit scan(const TriangleMesh& mesh, Vec3 o, Vec3 d, double tmin) {
    auto fl = [](Vec3 v) { return Vec3{double(float(v.x)), double(float(v.y)), double(float(v.z))}; };
    ScanHit best;
    for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
        Vec3 p0 = fl(mesh.vertices[mesh.triangles[f][0]]);
        Vec3 e1 = fl(mesh.vertices[mesh.triangles[f][1]]) - p0, e2 = fl(mesh.vertices[mesh.triangles[f][2]]) - p0;
        Vec3 pv = cross(d, e2);
        double det = dot(e1, pv);
        if (det == 0.0) continue;
        double inv_det = 1.0 / det;
        Vec3 tv = o - p0;
        double u = dot(tv, pv) * inv_det;
        if (u < 0.0 || u > 1.0) continue;
        Vec3 qv = cross(tv, e1);
        double v = dot(d, qv) * inv_det;
        if (v < 0.0 || u + v > 1.0) continue;
        double t = dot(e2, qv) * inv_det;
        if (t > tmin && (t < best.t || (t == best.t && best.face != kNoIndex && f < best.face))) best = {t, f};
    }
    return best;
}

Affine turn_z(double a) {
    Affine r;
    r.m = {{{std::cos(a), -std::sin(a), 0, 0}, {std::sin(a), std::cos(a), 0, 0}, {0, 0, 1, 0}}};
    return r;
}

Primitive mesh_leaf(uint32_t shape, const Affine& transform, uint32_t input_index) {
    Primitive p;
    p.kind = PrimitiveKind::Mesh;
    p.shape = shape;
    p.transform = transform;
    p.input_index = input_index;
    return p;
}

TEST(MeshBvh, LongTrianglesAreSplitAndThePiecesCoverThem) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        Rng rng(seed);
        TriangleMesh m = heightmap(rng, 12 + int(rng() % 16), test::uniform(rng, 0.1, 1.5), seed % 2 == 0);
        std::vector<TriangleReference> refs = mesh_references(m);
        ASSERT_GT(refs.size(), m.triangles.size()) << "seed " << seed << ": no triangle was split";
        ASSERT_LE(refs.size(), m.triangles.size() + m.triangles.size() / 2);
        std::vector<std::vector<Box>> boxes(m.triangles.size());
        for (const TriangleReference& r : refs) {
            ASSERT_LT(r.triangle, m.triangles.size());
            boxes[r.triangle].push_back(r.box);
        }
        for (uint32_t f = 0; f < m.triangles.size(); ++f) {
            ASSERT_FALSE(boxes[f].empty()) << "triangle " << f << " has no reference";
            // Points of the float triangle, its corners and edges included: each strictly inside
            // one of its pieces' boxes.
            Vec3 c[3];
            for (int k = 0; k < 3; ++k) {
                Vec3 v = m.vertices[m.triangles[f][size_t(k)]];
                c[k] = {double(float(v.x)), double(float(v.y)), double(float(v.z))};
            }
            for (int s = 0; s < 200; ++s) {
                double a = test::uniform(rng, 0, 1), b = test::uniform(rng, 0, 1);
                if (s < 3) a = s == 1, b = s == 2;
                else if (s < 6) b = 0;
                else if (a + b > 1) a = 1 - a, b = 1 - b;
                Vec3 p = c[0] + (c[1] - c[0]) * a + (c[2] - c[0]) * b;
                bool inside = false;
                for (const Box& bx : boxes[f])
                    inside |= p.x > bx.min.x && p.x < bx.max.x && p.y > bx.min.y && p.y < bx.max.y && p.z > bx.min.z &&
                              p.z < bx.max.z;
                ASSERT_TRUE(inside) << "seed " << seed << " triangle " << f << " point " << s;
            }
        }
    }
}

TEST(MeshBvh, FirstSlotsHoldEveryTriangleOnceAndLeavesReachEveryTriangle) {
    Rng rng(7);
    TriangleMesh m = heightmap(rng, 16, 1.0, true);
    MeshBvh bvh = build_mesh_bvh(m);
    const size_t n = m.triangles.size();
    ASSERT_GT(bvh.triangle_order.size(), n);
    std::vector<uint32_t> first(bvh.triangle_order.begin(), bvh.triangle_order.begin() + long(n));
    std::sort(first.begin(), first.end());
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(first[i], i);
    std::set<uint32_t> reached;
    for (const kernel::CsgBvhNode& node : bvh.nodes) {
        if (node.info.x != 1u) continue;
        ASSERT_GE(node.info.y, n);
        ASSERT_LE(size_t(node.info.y) + node.info.z, bvh.triangle_order.size());
        for (uint32_t k = 0; k < node.info.z; ++k) reached.insert(bvh.triangle_order[node.info.y + k]);
    }
    EXPECT_EQ(reached.size(), n);
}

TEST(MeshBvh, MeshOfEvenTrianglesKeepsOneSlotPerTriangle) {
    Rng rng(3);
    TriangleMesh m = heightmap(rng, 6, 0.5, false);
    m.triangles.resize(72);  // the top grid alone: no long triangle (open, but only the BVH is built)
    EXPECT_EQ(build_mesh_bvh(m).triangle_order.size(), m.triangles.size());
}

// Triangles spaced ever wider apart (x = 1.5^(i/2), up to 1e15) and the heightmaps: the tree
// stays within the tracers' 64-entry BVH stack (a deeper one would silently lose subtrees).
uint32_t bvh_depth(const MeshBvh& bvh) {
    uint32_t deepest = 0;
    std::vector<std::pair<uint32_t, uint32_t>> todo{{0, 0}};
    while (!todo.empty()) {
        auto [node, depth] = todo.back();
        todo.pop_back();
        deepest = std::max(deepest, depth);
        const kernel::CsgBvhNode& n = bvh.nodes[node];
        if (n.info.x == 1u) continue;
        todo.push_back({n.info.y, depth + 1});
        todo.push_back({n.info.z, depth + 1});
    }
    return deepest;
}

TEST(MeshBvh, DepthStaysWithinTheTracersStack) {
    TriangleMesh m;
    for (uint32_t i = 0; i < 170; ++i) {
        double x = std::pow(1.5, double(i) / 2);
        uint32_t v = uint32_t(m.vertices.size());
        m.vertices.push_back({x, 0, 0});
        m.vertices.push_back({x * 1.001, 0, 0});
        m.vertices.push_back({x, x * 1e-3, 0});
        m.triangles.push_back({v, v + 1, v + 2});
    }
    EXPECT_LT(bvh_depth(build_mesh_bvh(m)), 64u);
    Rng rng(11);
    for (int k = 0; k < 4; ++k) EXPECT_LT(bvh_depth(build_mesh_bvh(heightmap(rng, 40 + 20 * k, 2.0, k % 2 == 0))), 64u);
}

// The kernel's crossing through the split BVH is the scan's: same t bit for bit, same triangle.
TEST(MeshLeaf, SplitBvhFindsTheScansLeastCrossing) {
    uint64_t checked = 0, hits = 0;
    for (uint64_t seed = 1; seed <= uint64_t(test::property_cases(40)); ++seed) {
        Rng rng(seed);
        Tree tree;
        int n = 8 + int(rng() % 24);
        tree.meshes.push_back(heightmap(rng, n, test::uniform(rng, 0.1, 4), seed % 2 == 0));
        tree.root = tree.add_leaf(mesh_leaf(0, {}, 0));
        FlatScene scene = flatten(tree);
        kernel::TraceContext ctx(scene);
        Box bounds{{0, 0, 0}, {double(n), double(n), 5}};
        std::vector<Ray> rays = test::random_rays(seed * 31 + 5, bounds, 400);
        // Rays through grid corners: several triangles meet there, so equal t (the tie rule) occur.
        for (int k = 0; k < 100; ++k) {
            const TriangleMesh& m = tree.meshes[0];
            Vec3 corner = m.vertices[size_t(rng() % m.vertices.size())];
            Vec3 dir = test::random_unit(rng);
            if (k % 2 == 0) dir = {0, 0, -1};
            Ray r;
            r.origin = corner - dir * 7.0;
            r.direction = dir;
            rays.push_back(r);
        }
        for (const Ray& r : rays) {
            double tmin = 0;
            // Several crossings along the ray, each re-shot from the last: the path the tracer takes.
            for (int k = 0; k < 8; ++k) {
                ScanHit want = scan(tree.meshes[0], r.origin, r.direction, tmin);
                kernel::CsgHit got = kernel::intersect_primitive(ctx.view(), 0, {r.origin.x, r.origin.y, r.origin.z},
                                                                 {r.direction.x, r.direction.y, r.direction.z}, tmin);
                ++checked;
                ASSERT_EQ(got.leaf == CSG_NONE, want.face == kNoIndex)
                    << "seed " << seed << " crossing " << k << " ray " << r.origin.x << " " << r.origin.y << " " << r.origin.z << " d "
                    << r.direction.x << " " << r.direction.y << " " << r.direction.z << " want t " << want.t << " face " << want.face << " tmin " << tmin;
                if (want.face == kNoIndex) break;
                ++hits;
                ASSERT_EQ(got.t, want.t) << "seed " << seed << " crossing " << k;
                ASSERT_EQ(got.face, want.face) << "seed " << seed << " crossing " << k;
                tmin = got.t;
            }
        }
    }
    EXPECT_GT(hits, checked / 2);
}

// example010's shape: the intersection of two heightmaps, one turned, and the other operations,
// traced by the kernel alone and through Embree, judged by the oracle.
TEST(MeshLeaf, TreesOfSplitHeightmapsMatchOracle) {
    uint64_t total = 0, mismatches = 0, hits = 0, aborted = 0;
    for (uint64_t seed = 1; seed <= uint64_t(test::property_cases(24)); ++seed) {
        Rng rng(seed * 977);
        Tree tree;
        int n = 8 + int(rng() % 16);
        tree.meshes.push_back(heightmap(rng, n, test::uniform(rng, 0.5, 4), seed % 2 == 1));
        tree.meshes.push_back(heightmap(rng, n, test::uniform(rng, 0.5, 4), seed % 3 == 0));
        Affine center = Affine::translation({-n / 2.0, -n / 2.0, 0});
        Affine turn = turn_z(test::uniform(rng, 0.2, 1.2));
        uint32_t a = tree.add_leaf(mesh_leaf(0, center, 0));
        // Lowered a little: two bottoms in one plane would be flush faces, another test's matter.
        uint32_t b = tree.add_leaf(mesh_leaf(1, Affine::translation({0, 0, -test::uniform(rng, 0.1, 0.5)}) * turn * center, 1));
        NodeKind op = seed % 3 == 0 ? NodeKind::Union : seed % 3 == 1 ? NodeKind::Intersection : NodeKind::Difference;
        tree.root = tree.add_operation(op, {a, b});
        FlatScene scene = flatten(tree);
        OracleRenderer oracle(scene);
        std::vector<Ray> rays = test::random_rays(seed, scene.bounds, 300);
        std::vector<RayHit> expected = test::trace_with(oracle, rays);
        std::vector<RayHit> kernel_hits = test::trace_kernel(scene, rays, &aborted);
        EmbreeRenderer cpu(scene);
        std::vector<RayHit> embree_hits = test::trace_with(cpu, rays);
        for (size_t i = 0; i < rays.size(); ++i) {
            total += 2;
            hits += expected[i].hit();
            for (const RayHit* got : {&kernel_hits[i], &embree_hits[i]}) {
                if (test::same_first_hit(*got, expected[i])) continue;
                if (++mismatches <= 3)
                    std::printf("seed %llu: %s\n", (unsigned long long)seed, test::describe(rays[i], *got, expected[i]).c_str());
            }
        }
    }
    std::printf("%llu traces (%llu rays hit), %llu mismatches\n", (unsigned long long)total, (unsigned long long)hits,
                (unsigned long long)mismatches);
    EXPECT_GE(1.0 - double(mismatches) / double(total), 0.9999);
    EXPECT_EQ(aborted, 0u);
    EXPECT_GT(hits, total / 8);
}

}  // namespace
}  // namespace csgray
