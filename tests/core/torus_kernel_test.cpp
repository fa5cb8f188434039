// The shared kernel's torus against hand-worked answers and against the oracle's independent
// torus (Ferrari's closed form + Newton): every crossing of a line, found by re-shooting from
// each returned t, must be the oracle's list, for thin (0.01), ordinary and horn (1) tubes,
// rotated and non-uniformly scaled, on lines chosen to be hard: grazing the tube, along the
// axis through the hole, through the axis, starting inside the tube.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/flatten.h"
#include "core/kernel.h"
#include "oracle/oracle.h"
#include "test_helpers.h"

namespace csgray {
namespace {

using Rng = std::mt19937_64;

using test::random_unit;
using test::uniform;

struct OneTorus {
    FlatScene scene;
    Affine to_world;
    OneTorus(double minor, const Affine& transform) : scene(test::one_torus_scene(minor, transform)), to_world(transform) {}
    double minor() const { return double(scene.primitives[0].params.x); }  // as stored: a float
    kernel::CsgHit shoot(Vec3 o, Vec3 d, double tmin) const {
        kernel::TraceContext ctx(scene);
        return kernel::intersect_primitive(ctx.view(), 0, {o.x, o.y, o.z}, {d.x, d.y, d.z}, tmin);
    }
    // Every crossing after tmin, by re-shooting from each returned t (what the traversal does).
    std::vector<kernel::CsgHit> all(Vec3 o, Vec3 d, double tmin) const {
        std::vector<kernel::CsgHit> out;
        for (kernel::CsgHit h = shoot(o, d, tmin); h.leaf != CSG_NONE && out.size() < 8; h = shoot(o, d, h.t))
            out.push_back(h);
        return out;
    }
};

TEST(TorusKernel, LineThroughTheCentreCrossesFourTimesWithOutwardNormals) {
    for (double minor : {0.01, 0.25, 0.999}) {
        OneTorus torus(minor, Affine{});
        double m = torus.minor();
        auto hits = torus.all({-5, 0, 0}, {1, 0, 0}, 0);
        std::vector<double> expected = {5 - (1 + m), 5 - (1 - m), 5 + (1 - m), 5 + (1 + m)};
        ASSERT_EQ(hits.size(), expected.size()) << "minor " << m;
        for (size_t i = 0; i < hits.size(); ++i) {
            EXPECT_NEAR(hits[i].t, expected[i], 1e-6) << "minor " << m << " crossing " << i;
            EXPECT_EQ(hits[i].enter, i % 2 == 0 ? 1u : 0u);
            // Entering from the -x side means the normal points against the ray, and so on.
            double nx = hits[i].n.x / std::sqrt(kernel::dot(hits[i].n, hits[i].n));
            EXPECT_NEAR(nx, hits[i].enter ? -1.0 : 1.0, 1e-6) << "minor " << m << " crossing " << i;
        }
    }
}

TEST(TorusKernel, HornTorusEntersAtTheOutsideAndLeavesAtTheOtherSide) {
    OneTorus torus(1.0, Affine{});
    // Through the centre, where the tube touches itself: the touch may show as an exit and an
    // entry at one t (a measure-zero event), the outer crossings are exact.
    auto hits = torus.all({-5, 0, 0}, {1, 0, 0}, 0);
    ASSERT_GE(hits.size(), 2u);
    EXPECT_NEAR(hits.front().t, 3, 1e-12);
    EXPECT_EQ(hits.front().enter, 1u);
    EXPECT_NEAR(hits.back().t, 7, 1e-12);
    EXPECT_EQ(hits.back().enter, 0u);
    for (const auto& h : hits) EXPECT_TRUE(std::fabs(h.t - 5) < 1e-12 || h.t == hits.front().t || h.t == hits.back().t);
}

TEST(TorusKernel, AxisThroughTheHoleMissesAndInsideTheTubeExits) {
    for (double minor : {0.01, 0.5, 1.0}) {
        OneTorus torus(minor, Affine{});
        double m = torus.minor();
        // The hole: even the horn torus, whose tube closes the hole at one point, is only touched.
        EXPECT_EQ(torus.shoot({0, 0, -4}, {0, 0, 1}, 0).leaf, CSG_NONE) << "minor " << m;
        // Straight up from the core circle: out through the top of the tube at t = m.
        kernel::CsgHit h = torus.shoot({1, 0, 0}, {0, 0, 2}, 0);
        ASSERT_NE(h.leaf, CSG_NONE);
        EXPECT_NEAR(h.t, m / 2, 1e-12);
        EXPECT_EQ(h.enter, 0u);
        EXPECT_GT(h.n.z, 0);
    }
}

TEST(TorusKernel, GrazingTheTopOfTheTubeHitsJustBelowAndMissesJustAbove) {
    for (double minor : {0.01, 0.25, 1.0}) {
        OneTorus torus(minor, Affine{});
        double m = torus.minor();
        for (double rel : {1e-3, 1e-6}) {
            double below = m * (1 - rel), above = m * (1 + rel);
            auto hits = torus.all({-5, 0, below}, {1, 0, 0}, 0);
            // Two short chords over the two sides of the ring: x = +-1 +- sqrt(m^2 - z^2).
            double half = std::sqrt(m * m - below * below);
            ASSERT_EQ(hits.size(), 4u) << "minor " << m << " rel " << rel;
            EXPECT_NEAR(hits[0].t, 5 - 1 - half, 1e-9 + 1e-6 * half);
            EXPECT_NEAR(hits[1].t, 5 - 1 + half, 1e-9 + 1e-6 * half);
            EXPECT_TRUE(torus.all({-5, 0, above}, {1, 0, 0}, 0).empty()) << "minor " << m << " rel " << rel;
        }
    }
}

// One hard line for a torus of tube radius m, in the local frame.
struct LocalLine {
    Vec3 o, d;
    const char* what;
};

LocalLine hard_line(Rng& rng, double m, int kind) {
    double phi = uniform(rng, 0, 2 * M_PI), theta = uniform(rng, 0, 2 * M_PI);
    Vec3 radial{std::cos(phi), std::sin(phi), 0};
    Vec3 normal = radial * std::cos(theta) + Vec3{0, 0, std::sin(theta)};
    Vec3 surface = radial + normal * m;
    switch (kind) {
        case 0: {  // tangent at a surface point, nudged a hair in or out along the normal
            Vec3 t = normalize(cross(normal, random_unit(rng)));
            double nudge = (rng() % 2 ? 1 : -1) * m * std::pow(10.0, -uniform(rng, 2, 6));
            Vec3 p = surface + normal * nudge;
            return {p - t * 4.0, t, "grazing"};
        }
        case 1:  // parallel to the axis through the hole, anywhere inside the inner radius
            return {Vec3{0, 0, -4} + radial * uniform(rng, 0, 1 - m), {0, 0, 1}, "axis"};
        case 2: {  // through the axis itself, at any slope
            Vec3 d = random_unit(rng);
            return {Vec3{0, 0, uniform(rng, -m, m)} - d * 4.0, d, "through the axis"};
        }
        case 3:  // from inside the tube
            return {radial + normal * (m * uniform(rng, 0, 0.999)), random_unit(rng), "inside"};
        default: {  // aimed at a random point near the torus
            Vec3 target = radial + normal * (m * uniform(rng, 0, 1.5));
            Vec3 o = random_unit(rng) * uniform(rng, 3, 8);
            return {o, target - o, "random"};
        }
    }
}

TEST(TorusKernel, EveryCrossingMatchesTheOracleOnHardLines) {
    Rng rng(7);
    int lines = 0, crossings = 0;
    for (double m : {0.01, 0.05, 0.25, 0.7, 1.0}) {
        for (int shape = 0; shape < 6; ++shape) {
            Affine transform = Affine{};
            if (shape > 0) {
                // Rotation * non-uniform scale * rotation: shears included.
                Vec3 s{uniform(rng, 0.3, 3), uniform(rng, 0.3, 3), uniform(rng, 0.3, 3)};
                transform = Affine::translation(random_unit(rng) * uniform(rng, 0, 3)) * test::random_axis_rotation(rng) * Affine::scaling(s) *
                            test::random_axis_rotation(rng);
            }
            OneTorus torus(m, transform);
            for (int i = 0; i < 300; ++i) {
                LocalLine l = hard_line(rng, m, i % 5);
                Vec3 o = transform.point(l.o), d = transform.vector(l.d);
                std::vector<Crossing> expected = oracle_crossings(torus.scene, Ray{o, d, 0});
                std::vector<kernel::CsgHit> got = torus.all(o, d, 0);
                // Two crossings closer than this are a touch the two solvers may resolve either
                // way (both skip a double root); the nudged grazing lines stay far above it.
                bool touch = false;
                for (size_t k = 1; k < expected.size(); ++k) touch |= expected[k].t - expected[k - 1].t < 1e-7;
                if (touch) continue;
                ++lines;
                if (got.size() != expected.size()) {
                    const kernel::CsgPrimitive& q = torus.scene.primitives[0];
                    std::printf("mismatching line: o %.17g %.17g %.17g d %.17g %.17g %.17g m %.9g\n", o.x, o.y, o.z, d.x, d.y, d.z, double(q.params.x));
                    for (int r = 0; r < 3; ++r)
                        std::printf("  world_to_local row %.9g %.9g %.9g %.9g\n", double(q.world_to_local[r].x), double(q.world_to_local[r].y),
                                    double(q.world_to_local[r].z), double(q.world_to_local[r].w));
                    for (const Crossing& c : expected) std::printf("  oracle crossing t %.17g enter %d\n", c.t, int(c.enter));
                }
                ASSERT_EQ(got.size(), expected.size()) << l.what << " line " << i << ", minor " << m << ", shape " << shape;
                for (size_t k = 0; k < got.size(); ++k) {
                    ++crossings;
                    EXPECT_NEAR(got[k].t, expected[k].t, 1e-9 * std::max(1.0, std::fabs(expected[k].t)))
                        << l.what << " line " << i << ", minor " << m << " crossing " << k;
                    EXPECT_EQ(got[k].enter == 1u, expected[k].enter) << l.what << " line " << i << " crossing " << k;
                    Vec3 n = normalize(Vec3{got[k].n.x, got[k].n.y, got[k].n.z});
                    EXPECT_GT(dot(n, expected[k].normal), 0.999) << l.what << " line " << i << " crossing " << k;
                }
            }
        }
    }
    EXPECT_GT(lines, 8000);
    EXPECT_GT(crossings, 10000);
}

TEST(TorusKernel, BoundsAreExactUnderAffineMaps) {
    Rng rng(3);
    for (double m : {0.01, 0.3, 1.0}) {
        for (int k = 0; k < 20; ++k) {
            Primitive p;
            p.kind = PrimitiveKind::Torus;
            p.torus_minor = m;
            Vec3 s{uniform(rng, 0.2, 4), uniform(rng, 0.2, 4), uniform(rng, 0.2, 4)};
            p.transform = Affine::translation(random_unit(rng)) * test::random_axis_rotation(rng) * Affine::scaling(s) * test::random_axis_rotation(rng);
            Box b = primitive_bounds(Tree{}, p);
            Box reached;
            for (int i = 0; i < 400; ++i)
                for (int j = 0; j < 100; ++j) {
                    double phi = 2 * M_PI * i / 400, theta = 2 * M_PI * j / 100;
                    Vec3 q{(1 + m * std::cos(theta)) * std::cos(phi), (1 + m * std::cos(theta)) * std::sin(phi), m * std::sin(theta)};
                    reached.expand(p.transform.point(q));
                }
            double size = b.diagonal();
            for (int a = 0; a < 3; ++a) {
                EXPECT_LE(b.min[a], reached.min[a] + 1e-12 * size);
                EXPECT_GE(b.max[a], reached.max[a] - 1e-12 * size);
                // The sampled surface comes within the sampling step of every face of the box.
                EXPECT_LT(reached.min[a] - b.min[a], 2e-3 * size);
                EXPECT_LT(b.max[a] - reached.max[a], 2e-3 * size);
            }
        }
    }
}

}  // namespace
}  // namespace csgray
