// The evaluation's shortcuts (issue 19) change nothing but time: the separation test calls apart
// only solids a plane separates; appending apart operands, spreading a difference's unions and
// evaluating a rotated subtree in its own frame give the volume and closedness plain corefinement gives (CGAL with every lever off is the judge), and
// the CLI's mesh cache serves a second conversion, with progress lines on stderr.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ground_truth/ground_truth.h"
#include "ground_truth/separation.h"
#include "ground_truth_support.h"
#include "test_helpers.h"

namespace csgray {
namespace {

Affine rotation_xyz(double ax, double ay) {
    Affine r;
    const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay);
    // Ry * Rx
    r.m = {{{cy, sy * sx, sy * cx, 0}, {0, cx, -sx, 0}, {-sy, cy * sx, cy * cx, 0}}};
    return r;
}

Affine then(const Affine& a, const Affine& b) {  // b after a
    Affine out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = j == 3 ? b.m[size_t(i)][3] : 0;
            for (int k = 0; k < 3; ++k) s += b.m[size_t(i)][size_t(k)] * a.m[size_t(k)][size_t(j)];
            out.m[size_t(i)][size_t(j)] = s;
        }
    return out;
}

Affine box_at(Vec3 lo, Vec3 size) {
    Affine a;
    a.m = {{{size.x, 0, 0, lo.x}, {0, size.y, 0, lo.y}, {0, 0, size.z, lo.z}}};
    return a;
}

std::vector<Vec3> box_corners(const Affine& t) {
    std::vector<Vec3> c;
    for (int i = 0; i < 8; ++i) c.push_back(t.point({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}));
    return c;
}

ground_truth::EvaluateOptions options(bool levers) {
    ground_truth::EvaluateOptions o;
    o.use_cache = false;
    o.levers = levers ? ground_truth::Levers{} : ground_truth::Levers{false, false, false, false, false};
    return o;
}

TEST(ExactLevers, SeparationNeedsAGapAlongSomeDirection) {
    const Affine rot = rotation_xyz(0.7, 0.4);
    Tree t;
    t.add_leaf(test::make_leaf(PrimitiveKind::Box, rot, 0));
    const std::vector<Vec3> dirs = ground_truth::separation_directions(t);
    ASSERT_GE(dirs.size(), 6u);  // the world's axes and the rotation's
    // Two unit cubes in the rotated frame, 0.1 apart along its x: their world boxes overlap, the
    // rotated x axis separates them.
    const auto a = ground_truth::extent_of(box_corners(then(box_at({0, 0, 0}, {1, 1, 1}), rot)), dirs);
    const auto b = ground_truth::extent_of(box_corners(then(box_at({1.1, 0.3, 0}, {1, 1, 1}), rot)), dirs);
    EXPECT_TRUE(ground_truth::separated(a, b));
    EXPECT_TRUE(ground_truth::separated(b, a));
    // Touching (a shared face) or overlapping: never apart.
    const auto touch = ground_truth::extent_of(box_corners(then(box_at({1, 0.3, 0}, {1, 1, 1}), rot)), dirs);
    const auto over = ground_truth::extent_of(box_corners(then(box_at({0.5, 0.5, 0.5}, {1, 1, 1}), rot)), dirs);
    EXPECT_FALSE(ground_truth::separated(a, touch));
    EXPECT_FALSE(ground_truth::separated(a, over));
    // Only the world axes: the rotated cubes' projections overlap on each.
    const std::vector<Vec3> world(dirs.begin(), dirs.begin() + 3);
    EXPECT_FALSE(ground_truth::separated(ground_truth::extent_of(box_corners(then(box_at({0, 0, 0}, {1, 1, 1}), rot)), world),
                                         ground_truth::extent_of(box_corners(then(box_at({1.1, 0.3, 0}, {1, 1, 1}), rot)), world)));
}

// Random rotated unions of boxes on a grid, some apart, some overlapping, some touching, and a
// box minus such a union (spread into single subtractions): the same volume as plain
// corefinement, closed, and for apart boxes the sum of their volumes (independent arithmetic).
TEST(ExactLevers, AppendAndSpreadGiveTheVolumeOfCorefinement) {
    std::mt19937 rng(19);
    const int cases = test::property_cases(3);
    for (int c = 0; c < cases; ++c) {
        const Affine rot = rotation_xyz(std::uniform_real_distribution<double>(0, 3)(rng),
                                        std::uniform_real_distribution<double>(0, 3)(rng));
        Tree t;
        std::vector<uint32_t> boxes;
        double apart_volume = 0;
        bool all_apart = c % 2 == 0;
        for (int i = 0; i < 4; ++i) {
            // Cells 1 apart; each box at most 0.8 wide, or (odd cases) up to 1.6 so neighbours meet.
            std::uniform_real_distribution<double> size(0.3, all_apart ? 0.8 : 1.6);
            const Vec3 lo{double(i % 3), double(i / 3), 0}, s{size(rng), size(rng), size(rng)};
            apart_volume += s.x * s.y * s.z;
            boxes.push_back(t.add_leaf(test::make_leaf(PrimitiveKind::Box, then(box_at(lo, s), rot), uint32_t(i))));
        }
        const uint32_t u = t.add_operation(NodeKind::Union, boxes);
        const uint32_t big = t.add_leaf(test::make_leaf(PrimitiveKind::Box, then(box_at({-0.2, -0.2, 0.1}, {3, 1.9, 0.5}), rot), 4));
        for (int root = 0; root < 2; ++root) {
            t.root = root == 0 ? u : t.add_operation(NodeKind::Difference, {big, u});
            ground_truth::EvaluatedMesh fast, plain;
            ASSERT_TRUE(ground_truth::evaluate(t, options(true), fast).ok) << c;
            ASSERT_TRUE(ground_truth::evaluate(t, options(false), plain).ok) << c;
            EXPECT_NEAR(fast.volume, plain.volume, 1e-9 * plain.volume) << "case " << c << " root " << root;
            EXPECT_NEAR(test::mesh_volume(fast.mesh), plain.volume, 1e-9 * plain.volume) << c;
            EXPECT_TRUE(test::closed_and_oriented(fast.mesh)) << c;
            EXPECT_EQ(fast.face_leaf.size(), fast.mesh.triangles.size());
            if (root == 0 && all_apart) {
                EXPECT_NEAR(fast.volume, apart_volume, 1e-9 * apart_volume) << c;
            }
        }
    }
}

// An intersection of apart solids is empty and a difference keeps its first operand whole.
TEST(ExactLevers, ApartOperandsOfIntersectionAndDifference) {
    Primitive a = test::make_leaf(PrimitiveKind::Box, {}, 0);
    Primitive b = test::make_leaf(PrimitiveKind::Box, box_at({1.5, 0, 0}, {1, 1, 1}), 1);
    ground_truth::EvaluatedMesh m;
    ASSERT_TRUE(ground_truth::evaluate(test::two_leaves(NodeKind::Intersection, a, b), options(true), m).ok);
    EXPECT_TRUE(m.mesh.triangles.empty());
    ASSERT_TRUE(ground_truth::evaluate(test::two_leaves(NodeKind::Difference, a, b), options(true), m).ok);
    EXPECT_NEAR(m.volume, 1, 1e-15);
    EXPECT_TRUE(test::closed_and_oriented(m.mesh));
}

// A tube of coaxial $fn = 100 cylinders whose bottoms are coplanar (candleStand's centre candle,
// its slowest boolean): the difference is the polygon annulus times the height (independent math: a regular n-gon of circumradius r has area n/2 r^2 sin(2 pi / n))
// and closed, with the levers on and off.
TEST(ExactLevers, CoaxialTubeOfManyCornersKeepsItsVolume) {
    constexpr double kPi = 3.14159265358979323846;
    for (bool levers : {true, false}) {
        Primitive outer = test::make_leaf(PrimitiveKind::Cone, Affine::scaling({4, 4, 7}), 0);
        outer.cone_r0 = outer.cone_r1 = 1;
        Primitive inner = test::make_leaf(PrimitiveKind::Cone, Affine::scaling({2, 2, 8}), 1);
        inner.cone_r0 = inner.cone_r1 = 1;
        const Tree t = test::two_leaves(NodeKind::Difference, outer, inner);
        ground_truth::EvaluateOptions o = options(levers);
        o.mode = ground_truth::Tessellation::Faceted;
        o.fn = 100;
        ground_truth::EvaluatedMesh m;
        ASSERT_TRUE(ground_truth::evaluate(t, o, m).ok);
        const double area = 100 / 2.0 * std::sin(2 * kPi / 100) * (16 - 4);
        EXPECT_NEAR(m.volume, 7 * area, 1e-12 * 7 * area) << levers;
        EXPECT_NEAR(test::mesh_volume(m.mesh), 7 * area, 1e-12 * 7 * area) << levers;
        EXPECT_TRUE(test::closed_and_oriented(m.mesh)) << levers;
    }
}

// The CLI: a second conversion of the same tree reads the mesh the first stored (same bytes),
// both say so on stderr with the booleans' summary line, and --no-cache evaluates again.
TEST(ExactLevers, SecondConvertIsServedFromTheMeshCache) {
    test::TempDir dir;
    test::write_file(dir.file("m.csg"),
                     "difference() {\n  cube(size = [10, 10, 10], center = false);\n"
                     "  multmatrix([[1, 0, 0, 2], [0, 1, 0, 2], [0, 0, 1, -1], [0, 0, 0, 1]]) cube(size = [2, 2, 12], center = false);\n"
                     "  multmatrix([[1, 0, 0, 6], [0, 1, 0, 6], [0, 0, 1, -1], [0, 0, 0, 1]]) cube(size = [2, 2, 12], center = false);\n}\n");
    const std::string env = "CSGRAY_CACHE_DIR=" + dir.file("cache") + " ";
    std::string first, second, third;
    ASSERT_EQ(test::run_command(env + test::csgray_binary() + " convert " + dir.file("m.csg") + " " + dir.file("a.stl") + " 2>&1", &first), 0)
        << first;
    EXPECT_NE(first.find("csgray: CGAL: mesh stored in the cache"), std::string::npos) << first;
    EXPECT_NE(first.find("csgray: CGAL: 2 booleans"), std::string::npos) << first;
    ASSERT_EQ(test::run_command(env + test::csgray_binary() + " convert " + dir.file("m.csg") + " " + dir.file("b.stl") + " 2>&1", &second), 0)
        << second;
    EXPECT_NE(second.find("csgray: CGAL: mesh read from the cache"), std::string::npos) << second;
    EXPECT_EQ(second.find("booleans"), std::string::npos) << second;
    EXPECT_EQ(test::read_file(dir.file("a.stl")), test::read_file(dir.file("b.stl")));
    ASSERT_EQ(test::run_command(env + test::csgray_binary() + " convert --no-cache " + dir.file("m.csg") + " " + dir.file("c.stl") + " 2>&1",
                                &third),
              0)
        << third;
    EXPECT_EQ(third.find("from the cache"), std::string::npos) << third;
    EXPECT_NE(third.find("csgray: CGAL: 2 booleans"), std::string::npos) << third;
}

}  // namespace
}  // namespace csgray
