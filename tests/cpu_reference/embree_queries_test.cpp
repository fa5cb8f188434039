// The Embree backend's three ways of handing rays to Embree (CSGRAY_EMBREE_QUERY: one ray at
// a time, coherent streams, 8-ray packets) must find the same first hits: the packet and stream
// callbacks find each ray's double-precision lane by its id, whatever order Embree calls in.
// The single-ray path is the reference (the oracle agreement tests cover it); ids may differ
// only where two primitives are hit at exactly the same t (either is right there).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "core/flatten.h"
#include "core/render_frame.h"
#include "cpu_reference/embree_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

// The renderer reads the variable when it is built; the variable is restored afterwards.
std::vector<RayHit> trace_as(const char* query, const FlatScene& scene, const std::vector<Ray>& rays,
                             std::span<const Affine> motion = {}) {
    const char* old = std::getenv("CSGRAY_EMBREE_QUERY");
    std::string saved = old ? old : "";
    setenv("CSGRAY_EMBREE_QUERY", query, 1);
    EmbreeRenderer r(scene);
    if (old) setenv("CSGRAY_EMBREE_QUERY", saved.c_str(), 1);
    else unsetenv("CSGRAY_EMBREE_QUERY");
    if (!motion.empty()) EXPECT_TRUE(r.set_object_transforms(motion).ok);
    return test::trace_with(r, rays);
}

void expect_same_hits(const std::vector<Ray>& rays, const std::vector<RayHit>& want, const std::vector<RayHit>& got,
                      const std::string& what) {
    size_t differ = 0, ties = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        bool same_t = std::memcmp(&want[i].t, &got[i].t, sizeof(double)) == 0 && want[i].hit() == got[i].hit();
        if (!same_t) {
            if (++differ <= 3) ADD_FAILURE() << what << ": " << test::describe(rays[i], got[i], want[i]);
            continue;
        }
        if (want[i].id != got[i].id) ++ties;
        else if (std::memcmp(&want[i].normal, &got[i].normal, sizeof(Vec3)) != 0) ++differ;
    }
    EXPECT_EQ(differ, 0u) << what;
    // A tie needs two primitives with one surface; random trees rarely have one.
    EXPECT_LE(ties, rays.size() / 100) << what;
}

std::vector<Ray> camera_rays(const FlatScene& s, int w, int h) {
    Camera cam = fit_camera(s.bounds, w, h);
    std::vector<Ray> rays;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) rays.push_back(cam.primary_ray(x, y, w, h));
    return rays;
}

TEST(EmbreeQueries, PacketsAndStreamsFindTheSingleRayHits) {
    for (uint64_t seed = 2220; seed < 2220 + uint64_t(test::property_cases(12)); ++seed) {
        FlatScene s = flatten(test::random_tree(seed));
        // Coherent primary rays (whole runs of one scene) and random rays from inside and
        // outside the root box (runs that mix the two scenes fall back to single rays).
        std::vector<Ray> rays = camera_rays(s, 61, 17);  // 1037: runs of 64 with a short tail
        auto random = test::random_rays(seed + 1, s.bounds, 700);
        rays.insert(rays.end(), random.begin(), random.end());
        auto single = trace_as("single", s, rays);
        for (const char* q : {"stream", "packet"})
            expect_same_hits(rays, single, trace_as(q, s, rays), std::string(q) + " seed " + std::to_string(seed));
    }
}

TEST(EmbreeQueries, PacketsAndStreamsFollowMovedObjects) {
    std::vector<std::vector<uint32_t>> primitives_of;
    Tree tree = test::several_objects(4, 2230, primitives_of);
    FlattenOptions options;
    options.root_operands_as_objects = true;
    FlatScene s = flatten(tree, options);
    ASSERT_EQ(s.objects.size(), 4u);
    std::vector<Affine> motion(4);
    for (size_t k = 0; k < 4; ++k) {
        Affine m;
        m.m = {{{1.1, 0.2, 0, 0.3 * double(k)}, {0, 0.9, 0.1, 0.5}, {0, 0, 1.2, -0.2}}};
        motion[k] = m;
    }
    // Once objects move every ray takes the objects' scene, so random rays come in whole runs too.
    std::vector<Ray> rays = camera_rays(s, 64, 48);
    auto random = test::random_rays(2231, s.bounds, 2000);
    rays.insert(rays.end(), random.begin(), random.end());
    auto single = trace_as("single", s, rays, motion);
    size_t hits = 0;
    for (const RayHit& h : single) hits += h.hit();
    EXPECT_GT(hits, 100u);  // the rays meet the moved objects
    for (const char* q : {"stream", "packet"}) expect_same_hits(rays, single, trace_as(q, s, rays, motion), q);
}

}  // namespace
}  // namespace csgray
