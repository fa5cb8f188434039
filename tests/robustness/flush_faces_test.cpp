// Flush faces between different representations (issue 18): a base solid and a tool whose faces
// the model means to coincide (through-holes, pockets, flush cutters, abutting and stacked
// unions, intersections sharing faces), each made as a box, a convex polyhedron, a triangle mesh
// leaf, an exact cylinder or a tessellated one, for every pair, under random rotations,
// non-uniform scales and offsets (fixed seeds). The stored faces then differ by rounding, and a
// tracer without the flush rule shows membranes. Judged by the oracle, which clusters crossings
// with the same tolerance independently of the kernel; anchored by rays whose answer is known
// from the construction (a through-hole is empty, a pocket's floor is where it was cut).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/flatten.h"
#include "core/flush_tolerance.h"
#include "core/kernel.h"
#include "cpu_reference/embree_renderer.h"
#include "geometry/unit_shapes.h"
#include "importers/freecad/fcstd_reader.h"
#include "oracle/oracle_renderer.h"
#include "pipeline/model.h"
#include "test_helpers.h"
#include "../gpu_renderer/gpu_test_support.h"

namespace csgray {
namespace {

using Rng = std::mt19937_64;

enum class Rep { Box, Polyhedron, Mesh, Cylinder, MeshCylinder };
constexpr Rep kReps[] = {Rep::Box, Rep::Polyhedron, Rep::Mesh, Rep::Cylinder, Rep::MeshCylinder};
const char* rep_name(Rep r) {
    switch (r) {
        case Rep::Box: return "box";
        case Rep::Polyhedron: return "polyhedron";
        case Rep::Mesh: return "mesh";
        case Rep::Cylinder: return "cylinder";
        case Rep::MeshCylinder: return "mesh_cylinder";
    }
    return "?";
}

// An axis-aligned block of the model frame; round representations fill the inscribed elliptic
// cylinder (same z range, so their caps lie in the block's top and bottom planes).
struct Block {
    Vec3 lo, hi;
};

// The unit cylinder (radius 1 about z, 0 <= z <= 1) -> the elliptic cylinder inscribed in b.
Affine cylinder_place(const Block& b) {
    const Vec3 size = b.hi - b.lo;
    return Affine::translation({b.lo.x + size.x / 2, b.lo.y + size.y / 2, b.lo.z}) *
           Affine::scaling({size.x / 2, size.y / 2, size.z});
}

// One solid of `rep` filling `b`, placed by `model` (model frame -> world).
Primitive make_leaf(Tree& tree, Rep rep, const Block& b, const Affine& model) {
    Primitive p;
    const Vec3 size = b.hi - b.lo;
    const Affine place = Affine::translation(b.lo) * Affine::scaling(size);  // unit block -> b
    switch (rep) {
        case Rep::Box:
            p.kind = PrimitiveKind::Box;
            p.transform = model * place;
            break;
        case Rep::Polyhedron: {
            ConvexPolyhedron poly;
            poly.planes = {{{1, 0, 0}, b.hi.x}, {{-1, 0, 0}, -b.lo.x}, {{0, 1, 0}, b.hi.y},
                           {{0, -1, 0}, -b.lo.y}, {{0, 0, 1}, b.hi.z}, {{0, 0, -1}, -b.lo.z}};
            for (const Vec3& c : geometry::unit_box_corners()) poly.vertices.push_back(place.point(c));
            p.kind = PrimitiveKind::ConvexPolyhedron;
            p.shape = uint32_t(tree.polyhedra.size());
            tree.polyhedra.push_back(poly);
            p.transform = model;
            break;
        }
        case Rep::Mesh:
        case Rep::MeshCylinder: {
            // Vertices in the model frame, as an exported mesh has them (openscad's STL of a
            // resize()d cube): only `model` is left to the leaf's transform.
            TriangleMesh m = rep == Rep::Mesh ? geometry::unit_box_mesh() : geometry::unit_cone(1, 1, 28);
            const Affine to_model = rep == Rep::Mesh ? place : cylinder_place(b);
            for (Vec3& v : m.vertices) v = to_model.point(v);
            p.kind = PrimitiveKind::Mesh;
            p.shape = uint32_t(tree.meshes.size());
            tree.meshes.push_back(m);
            p.transform = model;
            break;
        }
        case Rep::Cylinder:
            p.kind = PrimitiveKind::Cone;
            p.cone_r0 = p.cone_r1 = 1;
            p.transform = model * cylinder_place(b);
            break;
    }
    p.input_index = uint32_t(tree.primitives.size());
    return p;
}

enum class Config { ThroughHole, Pocket, TopCutter, AbuttingSide, Stacked, SharedTopHalf, SharedCaps };
constexpr Config kConfigs[] = {Config::ThroughHole, Config::Pocket, Config::TopCutter, Config::AbuttingSide,
                               Config::Stacked, Config::SharedTopHalf, Config::SharedCaps};
const char* config_name(Config c) {
    switch (c) {
        case Config::ThroughHole: return "through_hole";
        case Config::Pocket: return "pocket";
        case Config::TopCutter: return "top_cutter";
        case Config::AbuttingSide: return "abutting_side";
        case Config::Stacked: return "stacked";
        case Config::SharedTopHalf: return "shared_top_half";
        case Config::SharedCaps: return "shared_caps";
    }
    return "?";
}

struct FlushModel {
    Tree tree;
    Affine model;   // model frame -> world
    Block base, tool;
    Config config;
    std::string name;
};

// The base is [0,W]x[0,D]x[0,H]; the inner footprint lies inside the inscribed ellipse, so a round
// base holds it too. Every face the tool shares with the base lies in a plane of the base.
FlushModel make_model(Rep base_rep, Rep tool_rep, Config config, uint64_t seed) {
    Rng rng(seed);
    FlushModel m;
    m.config = config;
    m.name = std::string(rep_name(base_rep)) + "/" + rep_name(tool_rep) + "/" + config_name(config) + " seed " +
             std::to_string(seed);
    const double g = std::pow(10.0, test::uniform(rng, -1, 2));  // 0.1 to 100
    const Vec3 stretch{g * test::uniform(rng, 0.5, 2), g * test::uniform(rng, 0.5, 2), g * test::uniform(rng, 0.5, 2)};
    const Vec3 offset = Vec3{test::uniform(rng, -5, 5), test::uniform(rng, -5, 5), test::uniform(rng, -5, 5)} * g;
    m.model = Affine::translation(offset) * test::random_axis_rotation(rng) * Affine::scaling(stretch);
    const double W = test::uniform(rng, 0.6, 1.6), D = test::uniform(rng, 0.6, 1.6), H = test::uniform(rng, 0.4, 1.2);
    m.base = {{0, 0, 0}, {W, D, H}};
    // Inside the inscribed ellipse: a centred block of half-extents below 1/(2 sqrt 2) of the base's.
    const double fx = test::uniform(rng, 0.15, 0.33), fy = test::uniform(rng, 0.15, 0.33);
    const Vec3 in_lo{W * (0.5 - fx), D * (0.5 - fy), 0}, in_hi{W * (0.5 + fx), D * (0.5 + fy), H};
    NodeKind op = NodeKind::Difference;
    switch (config) {
        case Config::ThroughHole: m.tool = {in_lo, in_hi}; break;  // flush on both faces
        case Config::Pocket: m.tool = {{in_lo.x, in_lo.y, 0.6 * H}, in_hi}; break;  // flush on the top
        case Config::TopCutter: m.tool = {{0, 0, 0.5 * H}, {W, D, H}}; break;  // flush top and sides
        case Config::AbuttingSide:
            m.tool = {{W, 0, 0}, {2 * W, D, H}};
            op = NodeKind::Union;
            break;
        case Config::Stacked:
            m.tool = {{in_lo.x, in_lo.y, H}, {in_hi.x, in_hi.y, 1.5 * H}};
            op = NodeKind::Union;
            break;
        case Config::SharedTopHalf:
            m.tool = {{0, 0, 0.5 * H}, {W, D, 2 * H}};
            op = NodeKind::Intersection;
            break;
        case Config::SharedCaps:
            m.tool = {in_lo, in_hi};
            op = NodeKind::Intersection;
            break;
    }
    // Between a round and a rectangular representation the same block shares only the planar
    // faces (top, bottom): a round top cutter leaves a rectangular base's corners, a
    // rectangular one covers a round base's ellipse; both are still flush on the top.
    uint32_t a = m.tree.add_leaf(make_leaf(m.tree, base_rep, m.base, m.model));
    uint32_t b = m.tree.add_leaf(make_leaf(m.tree, tool_rep, m.tool, m.model));
    m.tree.root = m.tree.add_operation(op, {a, b});
    return m;
}

struct Tally {
    long rays = 0, wrong = 0;
    std::string first;
};

bool agree(const RayHit& got, const RayHit& truth) {
    if (got.hit() != truth.hit()) return false;
    if (!got.hit()) return true;
    if (std::abs(got.t - truth.t) > 1e-6 * std::max(1.0, std::abs(truth.t))) return false;
    return dot(got.normal, truth.normal) >= 0.99;
}

std::string describe_hit(const RayHit& h) {
    if (!h.hit()) return "miss";
    return "t " + std::to_string(h.t) + " prim " + std::to_string(h.primitive) + " n (" + std::to_string(h.normal.x) +
           ", " + std::to_string(h.normal.y) + ", " + std::to_string(h.normal.z) + ")";
}

// Two views: one from a random direction, one down the model's z axis with a small tilt, which
// looks into holes and pockets and along the shared side faces.
std::vector<Ray> view_rays(const FlushModel& m, const FlatScene& scene, uint64_t seed, int kW = 40, int kH = 30) {
    Rng rng(seed);
    std::vector<Ray> rays;
    const Vec3 centre = scene.bounds.center();
    const double dist = 2.5 * scene.bounds.diagonal();
    Vec3 down = normalize(m.model.vector({0, 0, 1}));
    Vec3 dirs[2] = {test::random_unit(rng), normalize(down + test::random_unit(rng) * 0.15)};
    for (const Vec3& d : dirs) {
        Camera cam;
        cam.target = centre;
        cam.eye = centre + d * dist;
        cam.up = std::abs(d.z) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
        cam.fov_degrees = 30;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) rays.push_back(cam.primary_ray(x, y, kW, kH));
    }
    return rays;
}

void judge(Renderer& r, const FlushModel& m, const std::vector<Ray>& rays, const std::vector<RayHit>& truth,
           Tally& tally) {
    std::vector<RayHit> got = test::trace_with(r, rays);
    for (size_t i = 0; i < rays.size(); ++i) {
        ++tally.rays;
        if (agree(got[i], truth[i])) continue;
        ++tally.wrong;
        if (tally.first.empty())
            tally.first = m.name + " by " + r.name() + ", ray " + std::to_string(i) + ": " + describe_hit(got[i]) +
                          " instead of " + describe_hit(truth[i]);
    }
}

// Every pair with `base` as the base, every configuration, two seeds: cpu (Embree plus the
// shared kernel) and the kernel alone against the oracle.
void check_base(Rep base) {
    Tally cpu, kernel;
    for (Rep tool : kReps)
        for (Config config : kConfigs)
            for (uint64_t k = 0; k < 2; ++k) {
                uint64_t seed = 1000 * uint64_t(base) + 100 * uint64_t(tool) + 10 * uint64_t(config) + k + 1;
                FlushModel m = make_model(base, tool, config, seed);
                FlatScene scene = flatten(m.tree);
                ASSERT_FALSE(scene.empty()) << m.name;
                ASSERT_GT(flush_tolerance(scene), 0) << m.name;
                std::vector<Ray> rays = view_rays(m, scene, seed * 31 + 7);
                OracleRenderer oracle(scene);
                std::vector<RayHit> truth = test::trace_with(oracle, rays);
                EmbreeRenderer embree(scene);
                judge(embree, m, rays, truth, cpu);
                std::vector<RayHit> k_hits = test::trace_kernel(scene, rays);
                for (size_t i = 0; i < rays.size(); ++i) {
                    ++kernel.rays;
                    if (!agree(k_hits[i], truth[i])) {
                        ++kernel.wrong;
                        if (kernel.first.empty())
                            kernel.first = m.name + " by the kernel, ray " + std::to_string(i) + ": " +
                                           describe_hit(k_hits[i]) + " instead of " + describe_hit(truth[i]);
                    }
                }
            }
    std::printf("%ld rays each: cpu %ld, kernel %ld wrong\n", cpu.rays, cpu.wrong, kernel.wrong);
    EXPECT_EQ(cpu.wrong, 0) << cpu.wrong << " of " << cpu.rays << " rays; first: " << cpu.first;
    EXPECT_EQ(kernel.wrong, 0) << kernel.wrong << " of " << kernel.rays << " rays; first: " << kernel.first;
}

TEST(FlushFaces, BoxBaseAgainstEveryToolMatchesTheOracle) { check_base(Rep::Box); }
TEST(FlushFaces, PolyhedronBaseAgainstEveryToolMatchesTheOracle) { check_base(Rep::Polyhedron); }
TEST(FlushFaces, MeshBaseAgainstEveryToolMatchesTheOracle) { check_base(Rep::Mesh); }
TEST(FlushFaces, CylinderBaseAgainstEveryToolMatchesTheOracle) { check_base(Rep::Cylinder); }
TEST(FlushFaces, MeshCylinderBaseAgainstEveryToolMatchesTheOracle) { check_base(Rep::MeshCylinder); }

// The same ball as two sphere leaves, one turned about its centre: everywhere coincident
// surfaces whose stored transforms round differently. Their difference is empty, their union
// and intersection the ball.
TEST(FlushFaces, CoincidentSpheresMatchTheOracle) {
    Tally cpu, kernel;
    for (NodeKind op : {NodeKind::Difference, NodeKind::Union, NodeKind::Intersection})
        for (uint64_t seed = 1; seed <= 6; ++seed) {
            Rng rng(seed * 977 + uint64_t(op));
            FlushModel m;
            m.name = std::string("spheres ") + to_string(op) + " seed " + std::to_string(seed);
            const double g = std::pow(10.0, test::uniform(rng, -1, 2));
            m.model = Affine::translation(Vec3{test::uniform(rng, -5, 5), 1, 2} * g) * test::random_axis_rotation(rng) *
                      Affine::scaling({g, g * test::uniform(rng, 0.5, 2), g});
            Primitive a, b;
            a.kind = b.kind = PrimitiveKind::Sphere;
            a.transform = m.model;
            b.transform = m.model * test::random_axis_rotation(rng);
            b.input_index = 1;
            uint32_t la = m.tree.add_leaf(a), lb = m.tree.add_leaf(b);
            m.tree.root = m.tree.add_operation(op, {la, lb});
            FlatScene scene = flatten(m.tree);
            std::vector<Ray> rays = view_rays(m, scene, seed);
            OracleRenderer oracle(scene);
            std::vector<RayHit> truth = test::trace_with(oracle, rays);
            long truth_hits = 0;
            for (const RayHit& h : truth) truth_hits += h.hit();
            // Independent of either tracer: the difference of a ball with itself is empty, but
            // for rays nearly tangent to it, where the two leaves' crossings are farther apart
            // than the tolerance (a near-double root amplifies rounding): a pixel or two.
            if (op == NodeKind::Difference) EXPECT_LE(truth_hits, 2) << m.name;
            else EXPECT_GT(truth_hits, 100) << m.name;
            EmbreeRenderer embree(scene);
            judge(embree, m, rays, truth, cpu);
            std::vector<RayHit> k_hits = test::trace_kernel(scene, rays);
            for (size_t i = 0; i < rays.size(); ++i) kernel.wrong += !agree(k_hits[i], truth[i]), ++kernel.rays;
        }
    EXPECT_EQ(cpu.wrong, 0) << cpu.wrong << " of " << cpu.rays << " rays; first: " << cpu.first;
    EXPECT_EQ(kernel.wrong, 0) << kernel.wrong << " of " << kernel.rays;
}

// Rays whose answer the construction gives, whatever the oracle says: down the model's z axis
// through the centre of the footprint.
TEST(FlushFaces, KnownAnswersDownTheAxis) {
    for (Rep base : kReps)
        for (Rep tool : kReps)
            for (Config config : {Config::ThroughHole, Config::Pocket, Config::TopCutter, Config::SharedCaps}) {
                FlushModel m = make_model(base, tool, config, 7 + 100 * uint64_t(base) + 10 * uint64_t(tool));
                FlatScene scene = flatten(m.tree);
                // Off the centre, where triangulated caps put an edge or a fan's vertex.
                const Vec3 c{0.513 * m.base.hi.x, 0.507 * m.base.hi.y, 0};
                const double H = m.base.hi.z;
                Ray ray;
                ray.origin = m.model.point({c.x, c.y, 3 * H});
                ray.direction = m.model.vector({0, 0, -1});  // t is measured in model z units
                // The model point where the solid is first met, if at all.
                double expect_t = kInfinity;
                if (config == Config::Pocket) expect_t = 3 * H - 0.6 * H;
                if (config == Config::TopCutter) expect_t = 3 * H - 0.5 * H;
                if (config == Config::SharedCaps) expect_t = 2 * H;
                OracleRenderer oracle(scene);
                EmbreeRenderer embree(scene);
                for (Renderer* r : {static_cast<Renderer*>(&oracle), static_cast<Renderer*>(&embree)}) {
                    RayHit h = test::trace_with(*r, {ray})[0];
                    if (expect_t == kInfinity) {
                        EXPECT_FALSE(h.hit()) << m.name << " by " << r->name() << ": " << describe_hit(h);
                    } else {
                        ASSERT_TRUE(h.hit()) << m.name << " by " << r->name();
                        EXPECT_NEAR(h.t, expect_t, 1e-5 * 3 * H) << m.name << " by " << r->name();
                    }
                }
            }
}

// The tests above can fail: the same scenes traced with the tolerance off show the membranes
// the issue describes (flush faces of different representations do not tie exactly).
TEST(FlushFaces, WithoutTheToleranceTheKernelShowsMembranes) {
    long wrong = 0;
    for (Rep base : {Rep::Box, Rep::Mesh})
        for (Rep tool : {Rep::Mesh, Rep::Polyhedron, Rep::Cylinder})
            for (Config config : {Config::ThroughHole, Config::TopCutter}) {
                FlushModel m = make_model(base, tool, config, 5 + 10 * uint64_t(base) + uint64_t(tool));
                FlatScene scene = flatten(m.tree);
                std::vector<Ray> rays = view_rays(m, scene, 3);
                OracleRenderer oracle(scene);
                std::vector<RayHit> truth = test::trace_with(oracle, rays);
                kernel::TraceContext ctx(scene);
                ctx.view().flush_tolerance = 0;
                for (size_t i = 0; i < rays.size(); ++i) {
                    const Ray& r = rays[i];
                    kernel::CsgStats stats;
                    kernel::CsgHit h = kernel::trace(ctx.view(), {r.origin.x, r.origin.y, r.origin.z},
                                                     {r.direction.x, r.direction.y, r.direction.z}, r.tmin, 0,
                                                     default_iteration_bound(scene), stats);
                    wrong += !agree(to_ray_hit(scene, h), truth[i]);
                }
            }
    std::printf("without the tolerance: %ld wrong rays\n", wrong);
    EXPECT_GT(wrong, 50);
}

// A BRep mesh: FreeCAD's filleted box (tests/importers/freecad/fixtures/breps.FCStd, made by
// the real FreeCAD, tessellated by the importer with OCCT), with a tool of every representation
// flush with its flat top and bottom: the exact bore through a tessellated BRep of the issue.
TEST(FlushFaces, BrepMeshWithEveryToolMatchesTheOracle) {
    Tree doc;
    freecad::FcstdReadOptions coarse;  // FreeCAD's own view tolerances: few triangles for the oracle
    Status st = freecad::read_fcstd_file(test::source_path("tests/importers/freecad/fixtures/breps.FCStd"), doc,
                                         nullptr, coarse);
    ASSERT_TRUE(st.ok) << st.to_string();
    const Primitive* brep = nullptr;
    for (const Primitive& p : doc.primitives)
        if (p.kind == PrimitiveKind::Mesh && p.where.object == "Fillet") brep = &p;
    ASSERT_NE(brep, nullptr) << "the fixture's Fillet object as a mesh leaf";
    std::printf("BRep mesh: %zu triangles\n", doc.meshes[brep->shape].triangles.size());
    const Box b = primitive_bounds(doc, *brep);
    const Vec3 size = b.max - b.min;
    // Inside the flat part of the faces (fillet radius 0.6 of 3): the middle half.
    const Vec3 in_lo = b.min + size * 0.25, in_hi = b.max - size * 0.25;
    Tally cpu, kernel;
    // As FreeCAD placed it, and turned at random.
    for (uint64_t seed = 1; seed <= 2; ++seed)
        for (Rep tool : kReps)
            for (Config config : {Config::ThroughHole, Config::Pocket, Config::Stacked, Config::SharedCaps}) {
                Rng rng(seed * 131 + uint64_t(tool) * 7 + uint64_t(config));
                FlushModel m;
                m.name = std::string("brep/") + rep_name(tool) + "/" + config_name(config) + " seed " + std::to_string(seed);
                m.model = seed == 1 ? Affine{} : test::random_axis_rotation(rng);
                Primitive base = *brep;
                base.shape = 0;
                base.transform = m.model * brep->transform;
                m.tree.meshes.push_back(doc.meshes[brep->shape]);
                Block t{{in_lo.x, in_lo.y, b.min.z}, {in_hi.x, in_hi.y, b.max.z}};
                if (config == Config::Pocket) t.lo.z = b.max.z - 0.4 * size.z;
                if (config == Config::Stacked) t = {{in_lo.x, in_lo.y, b.max.z}, {in_hi.x, in_hi.y, b.max.z + 0.5 * size.z}};
                const NodeKind op = config == Config::SharedCaps ? NodeKind::Intersection
                                    : config == Config::Stacked  ? NodeKind::Union
                                                                 : NodeKind::Difference;
                uint32_t la = m.tree.add_leaf(base);
                uint32_t lb = m.tree.add_leaf(make_leaf(m.tree, tool, t, m.model));
                m.tree.root = m.tree.add_operation(op, {la, lb});
                FlatScene scene = flatten(m.tree);
                std::vector<Ray> rays = view_rays(m, scene, seed * 17 + uint64_t(config), 24, 18);
                OracleRenderer oracle(scene);
                std::vector<RayHit> truth = test::trace_with(oracle, rays);
                EmbreeRenderer embree(scene);
                judge(embree, m, rays, truth, cpu);
                std::vector<RayHit> k_hits = test::trace_kernel(scene, rays);
                for (size_t i = 0; i < rays.size(); ++i) kernel.wrong += !agree(k_hits[i], truth[i]), ++kernel.rays;
                if (config == Config::ThroughHole) {
                    // Down the bore's axis the ray sees through the part (the construction's answer).
                    Ray down{m.model.point({(in_lo.x + in_hi.x) / 2 + 0.01, (in_lo.y + in_hi.y) / 2 + 0.02, b.max.z + 5}),
                             m.model.vector({0, 0, -1}), 0};
                    EXPECT_FALSE(test::trace_with(oracle, {down})[0].hit()) << m.name;
                    EXPECT_FALSE(test::trace_with(embree, {down})[0].hit()) << m.name;
                }
            }
    EXPECT_EQ(cpu.wrong, 0) << cpu.wrong << " of " << cpu.rays << " rays; first: " << cpu.first;
    EXPECT_EQ(kernel.wrong, 0) << kernel.wrong << " of " << kernel.rays;
}

// The two-line model through the real .scad path: resize() becomes a mesh leaf whose
// faces are flush with the cube's at y = 0 and y = 87, so the slot goes right through the wall.
// The rays along y through the slot's middle see through it; beside it they meet the face y = 0.
TEST(FlushFaces, TheResizedSlotGoesThroughTheWall) {
    CSGRAY_REQUIRE_OPENSCAD();
    test::TempDir dir;
    const std::string path = dir.file("slot.scad");
    test::write_file(path,
                     "difference() { cube([87,87,41.9]); resize([0,87,0]) translate([20,0,10]) cube([5,10,5]); }\n");
    pipeline::Model model;
    Status st = pipeline::load(path, {}, model);
    ASSERT_TRUE(st.ok) << st.to_string();
    bool has_mesh = false;
    for (const Primitive& p : model.tree.primitives) has_mesh |= p.kind == PrimitiveKind::Mesh;
    EXPECT_TRUE(has_mesh) << "the resize()d cube is expected as a mesh leaf";
    std::vector<Ray> rays;
    for (double x : {21.0, 22.5, 24.0})
        for (double z : {10.5, 12.5, 14.5}) rays.push_back({{x, -100, z}, {0, 1, 0}, 0});
    const size_t through = rays.size();
    for (double x : {19.0, 26.0}) rays.push_back({{x, -100, 12.5}, {0, 1, 0}, 0});
    rays.push_back({{22.5, -100, 9.0}, {0, 1, 0}, 0});
    rays.push_back({{22.5, -100, 16.0}, {0, 1, 0}, 0});
    // Also slightly tilted, so the rays cross the flush faces at an angle.
    for (size_t i = 0, n = rays.size(); i < n; ++i) {
        Ray r = rays[i];
        r.direction = normalize(Vec3{0.003, 1, -0.002});
        rays.push_back(r);
    }
    std::vector<std::unique_ptr<Renderer>> renderers;
    renderers.push_back(std::make_unique<EmbreeRenderer>(model.scene));
    renderers.push_back(std::make_unique<OracleRenderer>(model.scene));
    if (test::gpu_probe().ok) {
        std::unique_ptr<GpuRenderer> gpu;
        ASSERT_TRUE(GpuRenderer::create(model.scene, {}, gpu).ok);
        renderers.push_back(std::move(gpu));
    }
    for (auto& r : renderers) {
        std::vector<RayHit> hits = test::trace_with(*r, rays);
        for (size_t i = 0; i < rays.size(); ++i) {
            const bool in_slot = i % (rays.size() / 2) < through;
            const Vec3 o = rays[i].origin;
            if (in_slot) {
                EXPECT_FALSE(hits[i].hit()) << r->name() << ": a membrane in the slot at x " << o.x << " z " << o.z
                                            << ": " << describe_hit(hits[i]);
            } else {
                ASSERT_TRUE(hits[i].hit()) << r->name() << " at x " << o.x << " z " << o.z;
                EXPECT_NEAR(hits[i].t * rays[i].direction.y, 100, 1e-3) << r->name();
            }
        }
    }
}

// The GPU tracer in float (llvmpipe here) on the same scenes: at most 1e-4 of the rays differ.
TEST(FlushFaces, GpuMatchesTheOracle) {
    CSGRAY_SKIP_WITHOUT_GPU();
    Tally gpu;
    for (Rep base : kReps)
        for (Rep tool : kReps)
            for (Config config : kConfigs) {
                uint64_t seed = 1000 * uint64_t(base) + 100 * uint64_t(tool) + 10 * uint64_t(config) + 1;
                FlushModel m = make_model(base, tool, config, seed);
                FlatScene scene = flatten(m.tree);
                std::vector<Ray> rays = view_rays(m, scene, seed * 31 + 7, 28, 21);
                OracleRenderer oracle(scene);
                std::vector<RayHit> truth = test::trace_with(oracle, rays);
                std::unique_ptr<GpuRenderer> r;
                ASSERT_TRUE(GpuRenderer::create(scene, {}, r).ok);
                std::vector<RayHit> got = test::trace_with(*r, rays);
                for (size_t i = 0; i < rays.size(); ++i) {
                    ++gpu.rays;
                    // Float: depths to 1e-4 relative (docs/gpu_renderer.md).
                    bool ok = got[i].hit() == truth[i].hit() &&
                              (!got[i].hit() || (std::abs(got[i].t - truth[i].t) <= 1e-4 * std::max(1.0, truth[i].t) &&
                                                 dot(got[i].normal, truth[i].normal) >= 0.99));
                    if (!ok && gpu.first.empty())
                        gpu.first = m.name + " ray " + std::to_string(i) + ": " + describe_hit(got[i]) + " instead of " +
                                    describe_hit(truth[i]);
                    gpu.wrong += !ok;
                }
            }
    std::printf("gpu: %ld of %ld rays differ from the oracle\n", gpu.wrong, gpu.rays);
    EXPECT_LE(double(gpu.wrong), 1e-4 * double(gpu.rays)) << gpu.wrong << " of " << gpu.rays << "; first: " << gpu.first;
}

}  // namespace
}  // namespace csgray
