// The `mesh` backend (CGAL's evaluated mesh on Embree triangles) against the CSG tracers on
// random trees: within the tessellation tolerance of the oracle for smooth leaves, and to 1e-5
// relative depth of the CPU tracer for faceted trees, where both see the very same solid.
#include <gtest/gtest.h>

#include "core/camera.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "cpu_reference/embree_renderer.h"
#include "cpu_reference/mesh_renderer.h"
#include "ground_truth/ground_truth.h"
#include "ground_truth_support.h"
#include "oracle/oracle_renderer.h"
#include "test_helpers.h"

namespace csgray {
namespace {

constexpr int kSize = 48;

// Trees small enough that CGAL takes well under a second each.
test::RandomTreeOptions small_trees() { return {2, 4, 0.2, 1.0}; }

// A pixel next to a hit/miss change or a depth jump in either frame: a silhouette, where a
// tessellated and an exact surface may legitimately disagree.
bool near_silhouette(const Frame& a, const Frame& b, int x, int y, double jump) {
    for (const Frame* f : {&a, &b})
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= f->width || ny >= f->height) return true;
                float d0 = f->depth[size_t(y * f->width + x)], d1 = f->depth[size_t(ny * f->width + nx)];
                if (std::isinf(d0) != std::isinf(d1)) return true;
                if (!std::isinf(d0) && std::fabs(d0 - d1) > jump) return true;
            }
    return false;
}

struct Evaluated {
    ground_truth::EvaluatedMesh mesh;
    FlatScene scene;
    Camera camera;
};

bool evaluate_tree(const Tree& tree, double chord_fraction, Evaluated& out, std::string& why) {
    ground_truth::EvaluateOptions o;
    o.use_cache = false;
    o.chord_fraction = chord_fraction;
    Status st = ground_truth::evaluate(tree, o, out.mesh);
    if (!st.ok) {
        why = st.to_string();
        return false;
    }
    out.scene = flatten(tree);
    // Framed on the solid itself (Cameron bounds can be much larger), so it fills the image.
    Box solid;
    for (const Vec3& v : out.mesh.mesh.vertices) solid.expand(v);
    out.camera = fit_camera(solid.empty() ? out.scene.bounds : solid, kSize, kSize);
    return true;
}

// What a comparison of one tree's two frames counts: pixels judged, and the reference's hits.
struct Compared {
    int checked = 0, hits = 0;
};

// Frames of a CSG tracer (`Reference`) and of the mesh backend for the first 5 random trees of
// seeds [first_seed, end_seed) that CGAL evaluates; `prepare` turns each random tree into the one
// compared, `compare(seed, tree, ev, reference_frame, mesh_frame, counts)` judges the frames.
template <class Reference, class Prepare, class Compare>
void compare_on_random_trees(uint64_t first_seed, uint64_t end_seed, Prepare prepare, Compare compare) {
    int compared_trees = 0, total_checked = 0, total_hits = 0;
    for (uint64_t seed = first_seed; compared_trees < 5 && seed < end_seed; ++seed) {
        Tree tree = test::random_tree(seed, small_trees());
        prepare(tree);
        if (::testing::Test::HasFatalFailure()) return;
        Evaluated ev;
        std::string why;
        // Random solids may touch along an edge (no manifold result): such trees are skipped,
        // the error itself is tested in evaluate_test.cpp.
        if (!evaluate_tree(tree, 2e-3, ev, why)) {
            ASSERT_NE(why.find("manifold"), std::string::npos) << why << "\n" << test::to_csg_text(tree);
            continue;
        }
        if (ev.scene.empty()) continue;
        ++compared_trees;
        Reference reference(ev.scene);
        MeshRenderer mesh(ev.scene, ev.mesh.mesh, ev.mesh.face_leaf);
        TraceStats stats;
        Frame a = test::traced_frame(reference, ev.scene, ev.camera, kSize, kSize, stats);
        Frame b = test::traced_frame(mesh, ev.scene, ev.camera, kSize, kSize, stats);
        Compared counts;
        compare(seed, tree, ev, a, b, counts);
        if (::testing::Test::HasFatalFailure()) return;
        total_checked += counts.checked, total_hits += counts.hits;
    }
    EXPECT_GE(compared_trees, 5);
    // Silhouette margins (a pixel each side at 48x48) must not swallow the comparison.
    EXPECT_GT(total_checked, total_hits / 3);
}

TEST(MeshRenderer, AgreesWithOracleWithinTessellationTolerance) {
    auto compare = [](uint64_t seed, const Tree& tree, const Evaluated& ev, const Frame& a, const Frame& b, Compared& counts) {
        const double diag = ev.scene.bounds.diagonal(), e = ev.mesh.chord_error;
        int bad = 0, mismatched = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                size_t i = size_t(y * kSize + x);
                bool ha = !std::isinf(a.depth[i]), hb = !std::isinf(b.depth[i]);
                counts.hits += ha;
                if (near_silhouette(a, b, x, y, 0.05 * diag)) continue;
                if (ha != hb) {
                    ++mismatched;
                    continue;
                }
                if (!ha) continue;
                ++counts.checked;
                // Inscribed facets sit within e of the surface along its normal; along the ray
                // that is e / |cos|, capped so grazing pixels are still judged.
                Ray r = ev.camera.primary_ray(x, y, kSize, kSize);
                double c = std::max(0.25, std::fabs(dot(a.normal[i], normalize(r.direction))));
                if (std::fabs(a.depth[i] - b.depth[i]) > 2 * e / c + 1e-9 * diag) ++bad;
            }
        // A few pixels where CSG surfaces meet at a crease may differ by more; no more than 1%.
        EXPECT_LE(bad, counts.checked / 100) << "seed " << seed << "\n" << test::to_csg_text(tree);
        EXPECT_EQ(mismatched, 0) << "seed " << seed << "\n" << test::to_csg_text(tree);
    };
    compare_on_random_trees<OracleRenderer>(1, 40, [](Tree&) {}, compare);
}

TEST(MeshRenderer, FacetedTreeAgreesWithCpuTracerTo1e5) {
    auto facet = [](Tree& tree) {
        const Tree smooth = std::move(tree);
        ground_truth::TessellationOptions facets;
        facets.fn = 10;  // coarse, so facets are visible at 48x48 and CGAL stays quick
        ASSERT_TRUE(ground_truth::facet_tree(smooth, facets, tree).ok);
    };
    auto compare = [](uint64_t seed, const Tree& tree, const Evaluated& ev, const Frame& a, const Frame& b, Compared& counts) {
        const double diag = ev.scene.bounds.diagonal();
        int same_id = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                size_t i = size_t(y * kSize + x);
                counts.hits += !std::isinf(a.depth[i]);
                if (near_silhouette(a, b, x, y, 0.05 * diag)) continue;
                ASSERT_EQ(std::isinf(a.depth[i]), std::isinf(b.depth[i])) << "seed " << seed << " pixel " << x << "," << y;
                if (std::isinf(a.depth[i])) continue;
                ++counts.checked;
                EXPECT_LE(std::fabs(a.depth[i] - b.depth[i]), 1e-5 * a.depth[i])
                    << "seed " << seed << " pixel " << x << "," << y << "\n" << test::to_csg_text(tree);
                same_id += a.id[i] == b.id[i];
            }
        // Ids differ only where two leaves' faces coincide (both are right there).
        EXPECT_GE(same_id, counts.checked * 99 / 100) << "seed " << seed;
    };
    compare_on_random_trees<EmbreeRenderer>(100, 140, facet, compare);
}

// The subtracted sphere's inner wall reports the sphere's id and colour, the box's faces the box's.
TEST(MeshRenderer, HitsReportTheLeafTheFaceCameFrom) {
    Primitive box = test::make_leaf(PrimitiveKind::Box, Affine::translation({-1, -1, -1}) * Affine::scaling({2, 2, 2}), 0);
    Primitive ball = test::make_leaf(PrimitiveKind::Sphere, Affine::translation({0, 0, 1}) * Affine::scaling({0.8, 0.8, 0.8}), 1);
    ball.color = {1, 0, 0, 1};
    ball.has_color = true;
    Tree tree = test::two_leaves(NodeKind::Difference, box, ball);
    Evaluated ev;
    std::string why;
    ASSERT_TRUE(evaluate_tree(tree, 1e-3, ev, why)) << why;
    MeshRenderer mesh(ev.scene, ev.mesh.mesh, ev.mesh.face_leaf);
    std::vector<Ray> rays(2);
    rays[0] = {{0, 0, 5}, {0, 0, -1}, 0};    // down into the dent: the sphere's wall at z = 0.2
    rays[1] = {{0.95, 0, 5}, {0, 0, -1}, 0};  // beside it: the box's top at z = 1
    std::vector<RayHit> hits(2);
    TraceStats stats;
    EXPECT_TRUE(mesh.trace(rays, hits, stats).ok);
    EXPECT_EQ(hits[0].id, 1);
    EXPECT_NEAR(hits[0].t, 5 - 0.2, 1e-3 * 0.8);
    EXPECT_GT(hits[0].normal.z, 0.99);  // out of the solid: up, into the dent
    EXPECT_EQ(ev.scene.primitives[hits[0].primitive].color.x, 1.f);
    EXPECT_EQ(hits[1].id, 0);
    EXPECT_NEAR(hits[1].t, 4, 1e-12);
    // tmin past the first hit finds the next crossing, the box's bottom.
    rays[1].tmin = 4.5;
    EXPECT_TRUE(mesh.trace(rays, hits, stats).ok);
    EXPECT_NEAR(hits[1].t, 6, 1e-12);
    EXPECT_LT(hits[1].normal.z, -0.99);
}

}  // namespace
}  // namespace csgray
