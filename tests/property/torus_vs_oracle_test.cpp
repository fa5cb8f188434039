// Torus-heavy random trees against the all-intersections oracle: the kernel on the whole tree
// (the GPU's path) and the Embree renderer must report the oracle's first hit. Beside the random
// rays each torus gets the rays that are hard for a quartic: tangent to its tube (nudged a hair
// in or out), parallel to its axis through the hole, through its axis, and starting inside the
// tube; tubes range from 0.01 to the horn torus (1), under non-uniform scales and mirrors.
// Fixed seeds; a failure prints the seed, the ray and the tree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/flatten.h"
#include "core/kernel.h"
#include "cpu_reference/embree_renderer.h"
#include "oracle/oracle_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using Rng = std::mt19937_64;

constexpr int kTrees = 600;
constexpr double kRequiredAgreement = 0.9999;

using test::random_unit;
using test::trace_kernel;
using test::trace_with;
using test::uniform;

Tree torus_tree(uint64_t seed) {
    Rng rng(seed);
    Tree tree;
    int leaves = 1 + int(rng() % 10);
    std::vector<uint32_t> pool;
    for (int i = 0; i < leaves; ++i) {
        Primitive p;
        p.input_index = uint32_t(i);
        uint64_t kind = rng() % 10;
        Affine center;
        if (kind < 7) {
            p.kind = PrimitiveKind::Torus;
            uint64_t pick = rng() % 6;
            p.torus_minor = pick == 0 ? 0.01 : pick == 1 ? 1.0 : uniform(rng, 0.03, 0.8);
            double s = 0.6 / (1 + p.torus_minor);
            center = Affine::scaling({s, s, s});
        } else if (kind < 9) {
            p.kind = PrimitiveKind::Sphere;
            center = Affine::scaling({0.5, 0.5, 0.5});
        } else {
            p.kind = PrimitiveKind::Box;
            center = Affine::translation({-0.5, -0.5, -0.5});
        }
        Vec3 scale{uniform(rng, 0.4, 1.8), uniform(rng, 0.4, 1.8), uniform(rng, 0.4, 1.8)};
        if (rng() % 8 == 0) scale.x = -scale.x;
        Vec3 offset{uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6)};
        p.transform = Affine::translation(offset) * test::random_axis_rotation(rng) * Affine::scaling(scale) * test::random_axis_rotation(rng) * center;
        p.where = {"torus tree", i + 1, 1, ""};
        pool.push_back(tree.add_leaf(p));
    }
    while (pool.size() > 1) {
        std::vector<uint32_t> children;
        for (int k = 0; k < 2; ++k) {
            size_t pick = rng() % pool.size();
            children.push_back(pool[pick]);
            pool.erase(pool.begin() + long(pick));
        }
        uint64_t op = rng() % 10;
        pool.push_back(tree.add_operation(op < 4 ? NodeKind::Union : op < 8 ? NodeKind::Difference : NodeKind::Intersection, children));
    }
    tree.root = pool[0];
    return tree;
}

// The hard rays of one torus, in world space.
void add_torus_rays(Rng& rng, const Primitive& p, std::vector<Ray>& rays) {
    const double m = p.torus_minor;
    const Affine& a = p.transform;
    for (int k = 0; k < 32; ++k) {
        double phi = uniform(rng, 0, 2 * M_PI), theta = uniform(rng, 0, 2 * M_PI);
        Vec3 radial{std::cos(phi), std::sin(phi), 0};
        Vec3 normal = radial * std::cos(theta) + Vec3{0, 0, std::sin(theta)};
        Vec3 o, d;
        switch (k % 4) {
            case 0: {  // tangent to the tube, nudged in or out
                Vec3 t = normalize(cross(normal, random_unit(rng)));
                double nudge = (rng() % 2 ? 1 : -1) * m * std::pow(10.0, -uniform(rng, 2, 6));
                o = radial + normal * (m + nudge) - t * 4.0, d = t;
                break;
            }
            case 1:  // along the axis through the hole
                o = Vec3{0, 0, -4} + radial * uniform(rng, 0, 1 - m), d = {0, 0, 1};
                break;
            case 2:  // through the axis
                d = random_unit(rng), o = Vec3{0, 0, uniform(rng, -m, m)} - d * 4.0;
                break;
            default:  // from inside the tube
                o = radial + normal * (m * uniform(rng, 0, 0.999)), d = random_unit(rng);
                break;
        }
        rays.push_back({a.point(o), a.vector(d), 0});
    }
}

TEST(TorusProperty, KernelAndEmbreeMatchOracleOnTorusTrees) {
    uint64_t total = 0, hits = 0, kernel_bad = 0, embree_bad = 0, special = 0;
    int printed = 0;
    for (uint64_t seed = 1; seed <= kTrees; ++seed) {
        Tree tree = torus_tree(seed);
        FlatScene scene = flatten(tree);
        std::vector<Ray> rays = test::random_rays(seed * 31 + 5, scene.bounds, 150);
        Rng rng(seed);
        size_t random_count = rays.size();
        for (const Primitive& p : tree.primitives)
            if (p.kind == PrimitiveKind::Torus) add_torus_rays(rng, p, rays);
        special += rays.size() - random_count;
        OracleRenderer oracle(scene);
        EmbreeRenderer embree(scene);
        std::vector<RayHit> expected = trace_with(oracle, rays);
        std::vector<RayHit> by_kernel = trace_kernel(scene, rays);
        std::vector<RayHit> by_embree = trace_with(embree, rays);
        for (size_t i = 0; i < rays.size(); ++i) {
            ++total;
            hits += expected[i].hit();
            bool k_ok = test::same_first_hit(by_kernel[i], expected[i]);
            bool e_ok = test::same_first_hit(by_embree[i], expected[i]);
            kernel_bad += !k_ok;
            embree_bad += !e_ok;
            if ((!k_ok || !e_ok) && printed++ < 3)
                std::printf("mismatch: seed %llu, %s ray %zu: %s\n%s\n", (unsigned long long)seed, i < random_count ? "random" : "torus",
                            i, test::describe(rays[i], k_ok ? by_embree[i] : by_kernel[i], expected[i]).c_str(),
                            test::to_csg_text(tree).c_str());
        }
    }
    std::printf("%llu rays (%llu special, %llu hit): kernel %llu, embree %llu mismatches\n", (unsigned long long)total,
                (unsigned long long)special, (unsigned long long)hits, (unsigned long long)kernel_bad, (unsigned long long)embree_bad);
    EXPECT_GE(1.0 - double(kernel_bad) / double(total), kRequiredAgreement);
    EXPECT_GE(1.0 - double(embree_bad) / double(total), kRequiredAgreement);
    EXPECT_GT(special, total / 4);
    EXPECT_GT(hits, total / 4);
}

}  // namespace
}  // namespace csgray
