// oracle_volume against volumes known in closed form: every primitive kind under random
// rotations and non-uniform scales (volume = |det| x the unit solid's), and CSG operations
// whose result has an exact volume. Fixed seeds; 1% is the importer tests' budget, so the
// integrator must do markedly better.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/flatten.h"
#include "oracle/volume.h"

namespace csgray {
namespace {


Affine random_placement(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0, 1);
    double x = n(rng), y = n(rng), z = n(rng), w = n(rng), l = std::sqrt(x * x + y * y + z * z + w * w);
    x /= l, y /= l, z /= l, w /= l;
    std::uniform_real_distribution<double> s(0.5, 2), t(-3, 3);
    Affine r;
    r.m[0] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), t(rng)};
    r.m[1] = {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), t(rng)};
    r.m[2] = {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), t(rng)};
    return r * Affine::scaling({s(rng), s(rng), s(rng)});
}

TEST(OracleVolume, PrimitivesUnderRandomAffineMaps) {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 12; ++trial) {
        Tree tree;
        Primitive p;
        p.transform = random_placement(rng);
        double unit = 0;
        switch (trial % 4) {
            case 0: p.kind = PrimitiveKind::Box, unit = 1; break;
            case 1: p.kind = PrimitiveKind::Sphere, unit = 4 * kPi / 3; break;
            case 2: p.kind = PrimitiveKind::Cone, p.cone_r0 = 1, p.cone_r1 = 0.4, unit = kPi * (1 + 0.4 + 0.16) / 3; break;
            case 3: p.kind = PrimitiveKind::Torus, p.torus_minor = 0.3, unit = 2 * kPi * kPi * 0.09; break;
        }
        tree.root = tree.add_leaf(p);
        double expected = unit * std::fabs(p.transform.determinant());
        EXPECT_NEAR(oracle_volume(flatten(tree)), expected, 0.003 * expected) << to_string(p.kind);
    }
}

TEST(OracleVolume, CsgOperationsWithExactVolumes) {
    Tree tree;
    Primitive a, b, s;
    a.transform = Affine::scaling({2, 2, 2});                        // [0,2]^3
    b.transform = Affine::translation({1, 1, 1}) * Affine::scaling({2, 2, 2});  // [1,3]^3
    s.kind = PrimitiveKind::Sphere;
    s.transform = Affine::scaling({0.8, 0.8, 0.8});                 // an eighth inside the cube
    uint32_t la = tree.add_leaf(a), lb = tree.add_leaf(b), ls = tree.add_leaf(s);
    double eighth = kPi * 0.512 / 6;
    struct Case {
        NodeKind kind;
        std::vector<uint32_t> children;
        double volume;
    };
    for (const Case& c : {Case{NodeKind::Union, {la, lb}, 15}, Case{NodeKind::Intersection, {la, lb}, 1},
                          Case{NodeKind::Difference, {la, lb}, 7}, Case{NodeKind::Difference, {la, ls}, 8 - eighth}}) {
        Tree t = tree;
        t.root = t.add_operation(c.kind, c.children);
        EXPECT_NEAR(oracle_volume(flatten(t)), c.volume, 0.003 * c.volume) << to_string(c.kind);
    }
}

TEST(OracleVolume, ClosedMeshAndEmptyScene) {
    Tree tree;
    // A regular octahedron |x|+|y|+|z| <= 1: volume 4/3.
    tree.meshes.push_back({{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                           {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}});
    Primitive m;
    m.kind = PrimitiveKind::Mesh;
    m.shape = 0;
    m.transform = Affine::scaling({1, 2, 3});
    tree.root = tree.add_leaf(m);
    EXPECT_NEAR(oracle_volume(flatten(tree)), 4.0 / 3 * 6, 0.003 * 8);
    EXPECT_EQ(oracle_volume(flatten(Tree{})), 0.0);
}

}  // namespace
}  // namespace csgray
