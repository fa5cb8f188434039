// Coincident and touching faces: models whose rays meet two children at the same t (a cube
// minus a cube sharing a face, unions of abutting boxes, OpenSCAD's flush cutters). Every
// tracer must show the regularised solid, which CGAL's exact booleans (ground_truth/) give as
// a mesh; a wrong pixel is a hit/miss disagreement with that mesh (a speckle or a hole), a depth
// off by more than the backend's precision, or a normal on the wrong face. All models are boxes,
// so the mesh is exact (no tessellation error) and the expected count is 0 for cpu and oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cpu_reference/embree_renderer.h"
#include "oracle/oracle_renderer.h"
#include "core/flatten.h"
#include "core/render_frame.h"
#include "test_helpers.h"
#include "cpu_reference/mesh_renderer.h"
#include "ground_truth/ground_truth.h"
#include "importers/openscad/csg_reader.h"
#include "optimizer/optimize.h"
#include "../gpu_renderer/gpu_test_support.h"

namespace csgray {
namespace {

std::string at(double x, double y, double z, const std::string& child) {
    return "multmatrix([[1, 0, 0, " + std::to_string(x) + "], [0, 1, 0, " + std::to_string(y) + "], [0, 0, 1, " +
           std::to_string(z) + "], [0, 0, 0, 1]]) " + child;
}

// OpenSCAD's documented cube polyhedron (faces clockwise seen from outside) spanning lo..hi.
std::string box_polyhedron(Vec3 lo, Vec3 hi) {
    std::string pts;
    for (int i : {0, 1, 3, 2, 4, 5, 7, 6}) {  // OpenSCAD's order: around the bottom, then the top
        Vec3 p{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
        pts += (pts.empty() ? "" : ", ") + std::string("[") + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
               std::to_string(p.z) + "]";
    }
    return "polyhedron(points = [" + pts +
           "], faces = [[0, 1, 2, 3], [4, 5, 1, 0], [7, 6, 5, 4], [5, 6, 2, 1], [6, 7, 3, 2], [7, 4, 0, 3]]);";
}

struct Model {
    const char* name;
    std::string csg;
    // A difference whose cutter shares a face with the minuend: the case csg_decide's tie rule
    // for differences exists for (core/shared/csg_table.glsl.h).
    bool flush_cutter = false;
};

std::vector<Model> models() {
    std::string grid = "union() {\n";
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 2; ++k) grid += "  " + at(4 * i, 4 * j, 4 * k, "cube(size = 4);") + "\n";
    grid += "}\n";
    return {
        // The flush cutter: the top half removed, its sides flush with the box's sides.
        {"flush_top_cutter", "difference() { cube(size = 10); " + at(0, 0, 5, "cube(size = [10, 10, 5]);") + " }", true},
        // A cutter sharing one face from outside: nothing is removed.
        {"touching_cutter", "difference() { cube(size = 10); " + at(10, 0, 0, "cube(size = 10);") + " }"},
        // A cutter flush on five faces: the right half removed.
        {"half_cutter", "difference() { cube(size = 10); " + at(5, 0, 0, "cube(size = [5, 10, 10]);") + " }", true},
        // A through hole whose cutter ends exactly on the top and bottom faces.
        {"flush_hole", "difference() { cube(size = 10); " + at(3, 3, 0, "cube(size = [4, 4, 10]);") + " }", true},
        // Two abutting boxes: one 20 x 10 x 10 box, the shared face invisible.
        {"abutting_union", "union() { cube(size = 10); " + at(10, 0, 0, "cube(size = 10);") + " }"},
        // Overlapping boxes with coplanar bottom and side faces.
        {"coplanar_union", "union() { cube(size = 10); cube(size = [10, 10, 5]); " + at(0, 0, 5, "cube(size = [10, 5, 5]);") + " }"},
        // The top half as an intersection: faces of both operands coincide on four sides.
        {"flush_intersection", "intersection() { cube(size = 10); " + at(0, 0, 5, "cube(size = [10, 10, 10]);") + " }"},
        // Abutting boxes, then a cutter flush with their shared face.
        {"nested_flush", "difference() { union() { cube(size = 10); " + at(10, 0, 0, "cube(size = 10);") + " } " +
                             at(5, 0, 5, "cube(size = [10, 10, 5]);") + " }", true},
        // 18 cubes in a grid: every inner face is shared by two of them.
        {"cube_grid", grid},
        // Different representations (issue 18): a scaled box and a polyhedron leaf whose faces
        // lie in the box's top and bottom planes. CGAL sees them coplanar (the same doubles);
        // the tracers see the box's face through its float inverse transform, a few ulps off the
        // polyhedron's float vertices, so only the flush tolerance makes them one event.
        {"polyhedron_hole", "difference() { cube(size = [10.1, 10.3, 9.7]); " + box_polyhedron({3, 3, 0}, {7, 7, 9.7}) + " }", true},
        {"polyhedron_pocket", "difference() { cube(size = [10.1, 10.3, 9.7]); " + box_polyhedron({3, 3, 6.1}, {7, 7, 9.7}) + " }", true},
        {"polyhedron_on_top", "union() { cube(size = [10.1, 10.3, 9.7]); " + box_polyhedron({3, 3, 9.7}, {7, 7, 13.3}) + " }"},
        {"polyhedron_shared_caps", "intersection() { cube(size = [10.1, 10.3, 9.7]); " + box_polyhedron({3, 3, 0}, {7.3, 7, 9.7}) + " }"},
    };
}

struct View {
    const char* name;
    Vec3 offset;  // eye - centre
    Vec3 up;
};

// A generic view, two near-axis views whose rays are almost parallel to the faces, and one
// from below; even frame sizes, so that no pixel ray lies exactly in a face's plane.
const View kViews[] = {
    {"generic", {37, -53, 29}, {0, 0, 1}},
    {"top", {0.3, 0.2, 60}, {0, 1, 0}},
    {"side", {-60, 0.25, 0.15}, {0, 0, 1}},
    {"below", {-21, 17, -44}, {0, 0, 1}},
};
constexpr int kWidth = 64, kHeight = 48;

struct Count {
    int hit_miss = 0, depth = 0, normal = 0, id = 0;
    std::string first;  // where the first wrong pixel was, for the failure message
    int wrong() const { return hit_miss + depth + normal; }
};

Count compare(const Frame& truth, const Frame& got, double depth_tol) {
    Count c;
    for (size_t i = 0; i < truth.depth.size(); ++i) {
        const bool th = std::isfinite(truth.depth[i]), gh = std::isfinite(got.depth[i]);
        std::string why;
        if (th != gh) {
            ++c.hit_miss;
            why = th ? "hole" : "speckle";
        } else if (th) {
            if (std::abs(truth.depth[i] - got.depth[i]) > depth_tol * std::max(1.0f, truth.depth[i])) {
                ++c.depth;
                why = "depth " + std::to_string(got.depth[i]) + " instead of " + std::to_string(truth.depth[i]);
            } else if (dot(truth.normal[i], got.normal[i]) < 0.99) {
                ++c.normal;
                why = "normal";
            }
            // Coplanar overlapping faces belong to either leaf; an id is only a label there.
            c.id += truth.id[i] != got.id[i];
        }
        if (!why.empty() && c.first.empty())
            c.first = "pixel (" + std::to_string(i % size_t(truth.width)) + ", " + std::to_string(i / size_t(truth.width)) + "): " + why;
    }
    return c;
}

Frame frame_of(Renderer& r, const FlatScene& scene, const Camera& cam) {
    TraceStats stats;
    return test::traced_frame(r, scene, cam, kWidth, kHeight, stats);
}

void check_backends(bool optimized) {
    for (const Model& m : models()) {
        Tree tree;
        ASSERT_TRUE(openscad::parse_csg(m.csg, std::string(m.name) + ".csg", tree).ok) << m.name;
        const FlatScene scene = optimized ? optimizer::optimize(tree) : flatten(tree);
        ground_truth::EvaluateOptions eo;
        eo.use_cache = false;
        ground_truth::EvaluatedMesh mesh;
        ASSERT_TRUE(ground_truth::evaluate(tree, eo, mesh).ok) << m.name;
        MeshRenderer truth_renderer(scene, mesh.mesh, mesh.face_leaf);
        const Vec3 centre = scene.bounds.center();
        for (const View& v : kViews) {
            Camera cam;
            cam.target = centre;
            cam.eye = centre + v.offset;
            cam.up = v.up;
            cam.fov_degrees = 30;
            const Frame truth = frame_of(truth_renderer, scene, cam);
            // Float on the GPU: depths agree to about 1e-5 relative (docs/gpu_renderer.md).
            for (auto [name, tol] : {std::pair<const char*, double>{"cpu", 1e-6}, {"oracle", 1e-6}, {"gpu", 1e-4}}) {
                std::unique_ptr<Renderer> r;
                if (std::string(name) == "gpu" && !test::gpu_probe().ok) continue;
                // The backends themselves on this scene, optimized or not (the registry's oracle
                // would trace the tree as written).
                if (std::string(name) == "cpu") r = std::make_unique<EmbreeRenderer>(scene);
                if (std::string(name) == "oracle") r = std::make_unique<OracleRenderer>(scene);
                if (std::string(name) == "gpu") {
                    std::unique_ptr<GpuRenderer> gpu;
                    ASSERT_TRUE(GpuRenderer::create(scene, {}, gpu).ok);
                    r = std::move(gpu);
                }
                const Count c = compare(truth, frame_of(*r, scene, cam), tol);
                EXPECT_EQ(c.wrong(), 0) << m.name << " seen " << v.name << (optimized ? " (optimized)" : "") << " by " << name
                                        << ": " << c.hit_miss << " hit/miss, " << c.depth << " depth, " << c.normal
                                        << " normal; first at " << c.first << "\n" << m.csg;
            }
        }
    }
}

TEST(CoincidentFaces, EveryBackendShowsTheRegularisedSolid) { check_backends(false); }

TEST(CoincidentFaces, TheOptimizedTreeShowsTheRegularisedSolidToo) { check_backends(true); }

}  // namespace
}  // namespace csgray
