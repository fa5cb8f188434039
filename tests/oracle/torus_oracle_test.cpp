// The oracle's torus (Ferrari + Newton) against answers worked out by hand, independent of the
// kernel: crossings of lines through the centre, the hole, the tube's top, a scaled torus, and
// membership by the torus inequality.
#include <gtest/gtest.h>

#include <cmath>

#include "core/flatten.h"
#include "core/tree.h"
#include "oracle/oracle.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// The tube radius as the scene stores it (a float), so hand answers use the same number.
double stored_minor(const FlatScene& s) { return double(s.primitives[0].params.x); }

TEST(TorusOracle, LineThroughTheCentreCrossesAtTheFourRadii) {
    for (double minor : {0.01, 0.25, 0.999}) {
        FlatScene s = test::one_torus_scene(minor);
        double m = stored_minor(s);
        std::vector<Crossing> xs = oracle_crossings(s, Ray{{-5, 0, 0}, {1, 0, 0}, 0});
        ASSERT_EQ(xs.size(), 4u) << "minor " << m;
        const double expected[4] = {5 - (1 + m), 5 - (1 - m), 5 + (1 - m), 5 + (1 + m)};
        for (int i = 0; i < 4; ++i) {
            EXPECT_NEAR(xs[i].t, expected[i], 1e-12);
            EXPECT_EQ(xs[i].enter, i % 2 == 0);
            EXPECT_NEAR(xs[i].normal.x, i % 2 == 0 ? -1 : 1, 1e-12);
        }
        RayHit h = oracle_trace(s, Ray{{-5, 0, 0}, {1, 0, 0}, 0});
        ASSERT_TRUE(h.hit());
        EXPECT_NEAR(h.t, 5 - (1 + m), 1e-12);
        // From inside the hole the first crossing is the inner wall, entering.
        h = oracle_trace(s, Ray{{0, 0, 0}, {0, 1, 0}, 0});
        ASSERT_TRUE(h.hit());
        EXPECT_NEAR(h.t, 1 - m, 1e-12);
        EXPECT_NEAR(h.normal.y, -1, 1e-12);
    }
}

TEST(TorusOracle, HornTorusIsOnlyTouchedAtItsCentre) {
    FlatScene s = test::one_torus_scene(1.0);
    // Along the axis: the single touching point is no crossing into the solid.
    EXPECT_FALSE(oracle_trace(s, Ray{{0, 0, -3}, {0, 0, 1}, 0}).hit());
    // Through the centre sideways: in at x = -2, out at x = 2; the touch at 0 changes nothing.
    RayHit h = oracle_trace(s, Ray{{-5, 0, 0}, {1, 0, 0}, 0});
    ASSERT_TRUE(h.hit());
    EXPECT_NEAR(h.t, 3, 1e-12);
    h = oracle_trace(s, Ray{{-5, 0, 0}, {1, 0, 0}, 3.5});
    ASSERT_TRUE(h.hit());
    EXPECT_NEAR(h.t, 7, 1e-9);
}

TEST(TorusOracle, AxisThroughTheHoleMissesAndInsideTheTubeExits) {
    for (double minor : {0.01, 0.5}) {
        FlatScene s = test::one_torus_scene(minor);
        double m = stored_minor(s);
        EXPECT_FALSE(oracle_trace(s, Ray{{0, 0, -3}, {0, 0, 1}, 0}).hit());
        EXPECT_TRUE(oracle_crossings(s, Ray{{0, 0, -3}, {0, 0, 1}, 0}).empty());
        RayHit h = oracle_trace(s, Ray{{1, 0, 0}, {0, 0, 1}, 0});
        ASSERT_TRUE(h.hit());
        EXPECT_NEAR(h.t, m, 1e-12);
        EXPECT_NEAR(h.normal.z, 1, 1e-12);
    }
}

TEST(TorusOracle, GrazingTheTopOfTheTube) {
    for (double minor : {0.01, 0.25}) {
        FlatScene s = test::one_torus_scene(minor);
        double m = stored_minor(s);
        double z = m * (1 - 1e-6), half = std::sqrt(m * m - z * z);
        RayHit h = oracle_trace(s, Ray{{-5, 0, z}, {1, 0, 0}, 0});
        ASSERT_TRUE(h.hit());
        EXPECT_NEAR(h.t, 4 - half, 1e-9);
        EXPECT_FALSE(oracle_trace(s, Ray{{-5, 0, m * (1 + 1e-6)}, {1, 0, 0}, 0}).hit());
    }
}

TEST(TorusOracle, NonUniformScaleKeepsWorldT) {
    FlatScene s = test::one_torus_scene(0.25, Affine::translation({0, 0, 1}) * Affine::scaling({2, 3, 0.5}));
    double m = stored_minor(s);
    // Along world x through the centre: the ring is stretched by 2 along x.
    RayHit h = oracle_trace(s, Ray{{-10, 0, 1}, {2, 0, 0}, 0});
    ASSERT_TRUE(h.hit());
    EXPECT_NEAR(h.t, (10 - 2 * (1 + m)) / 2, 1e-9);
    EXPECT_NEAR(h.normal.x, -1, 1e-9);
    // Down onto the top of the tube over (0, 3, .): z = 1 + 0.5 m.
    h = oracle_trace(s, Ray{{0, 3, 5}, {0, 0, -1}, 0});
    ASSERT_TRUE(h.hit());
    EXPECT_NEAR(h.t, 5 - (1 + 0.5 * m), 1e-9);
    EXPECT_NEAR(h.normal.z, 1, 1e-9);
}

TEST(TorusOracle, MembershipIsTheTube) {
    FlatScene s = test::one_torus_scene(0.25);
    double m = stored_minor(s);
    EXPECT_TRUE(oracle_inside(s, {1, 0, 0}));
    EXPECT_TRUE(oracle_inside(s, {0, -1 - 0.99 * m, 0}));
    EXPECT_FALSE(oracle_inside(s, {0, -1 - 1.01 * m, 0}));
    EXPECT_FALSE(oracle_inside(s, {0, 0, 0}));
    EXPECT_TRUE(oracle_inside(s, {std::sqrt(0.5), std::sqrt(0.5), 0.99 * m}));
    EXPECT_FALSE(oracle_inside(s, {std::sqrt(0.5), std::sqrt(0.5), 1.01 * m}));
}

}  // namespace
}  // namespace csgray
