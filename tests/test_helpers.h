// Shared checks and generators for the test suite: random CSG trees and rays with fixed seeds,
// a shrinker that reduces a failing tree to the smallest one that still fails, and a printer
// that writes a tree as OpenSCAD .csg text so a failure can be reproduced by hand.
#pragma once
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/flat_scene.h"
#include "core/frame.h"
#include "core/renderer.h"
#include "core/tree.h"

namespace csgray::test {

struct RandomTreeOptions {
    int min_leaves = 1;
    int max_leaves = 40;
    double nary_probability = 0.2;  // chance an operation takes 3-4 children instead of 2
    double spread = 1.0;            // scales the leaves' offsets: larger spreads, more disjoint boxes
};

// Every primitive kind, random rotations, non-uniform scales, all three operations.
Tree random_tree(uint64_t seed, const RandomTreeOptions& options = {});

// k random trees side by side (8 units apart, never overlapping) under one root union, so that
// object i of FlatScene::objects is operand i; primitives_of[i] lists its primitive indices.
Tree several_objects(int k, uint64_t seed, std::vector<std::vector<uint32_t>>& primitives_of);

// Rays from outside and from inside the scene's bounds; half are aimed at a random point of the
// bounds so most of them meet geometry.
std::vector<Ray> random_rays(uint64_t seed, const Box& bounds, int count);

// The tree as .csg text (multmatrix per leaf), for failure messages.
std::string to_csg_text(const Tree& tree);

// Greedily replaces operations by one of their children or drops children while `still_fails`
// holds; returns the smallest failing tree found.
Tree shrink_tree(const Tree& tree, const std::function<bool(const Tree&)>& still_fails);

// Uniform in [lo, hi).
double uniform(std::mt19937_64& rng, double lo, double hi);
// A uniformly random unit vector (normalized Gaussian triple).
Vec3 random_unit(std::mt19937_64& rng);
// A rotation by a uniform angle about a random_unit axis (Rodrigues), for the torus tests.
Affine random_axis_rotation(std::mt19937_64& rng);

// A torus primitive (PrimitiveKind::Torus) and the flat scene of that one leaf.
Primitive torus_primitive(double minor, const Affine& transform = {}, uint32_t input_index = 0);
FlatScene one_torus_scene(double minor, const Affine& transform = {});

// First hits of the shared kernel on the whole scene, without Embree: the GPU tracer's path.
// Counts the rays whose traversal aborted into *aborted when given.
std::vector<RayHit> trace_kernel(const FlatScene& scene, const std::vector<Ray>& rays, uint64_t* aborted = nullptr);
// First hits of a renderer on rays.
std::vector<RayHit> trace_with(Renderer& renderer, const std::vector<Ray>& rays);

// render_frame for tests: a failed trace is a test failure, the frame is returned either way.
Frame traced_frame(Renderer& renderer, const FlatScene& scene, const Camera& camera, int width, int height,
                   TraceStats& stats);

// Same hit/miss, t within rel_tol * max(1, |t|), and normals pointing the same way.
bool same_first_hit(const RayHit& a, const RayHit& b, double rel_tol = 1e-6);
std::string describe(const Ray& r, const RayHit& a, const RayHit& b);

// A temporary folder removed at the end of the test.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

// Runs a shell command line, returns its exit status and captures stdout+stderr.
int run_command(const std::string& command, std::string* output = nullptr);

// How many random cases a property test runs: `full`, times $CSGRAY_PROPERTY_SCALE when that is
// in (0, 1] (at least 1). The sanitizer run in CI uses 0.1: a memory error shows on any tree, and
// the full counts run in the main suite.
int property_cases(int full);

// A whole file as bytes ("" when it cannot be read), and bytes written as a whole file.
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& bytes);

std::string source_path(const std::string& relative);  // a path in the repository

// Whether the real openscad runs here (asked once per process).
bool have_openscad();

// A gtest parameter name from a file name or path: every character that is not a letter or a
// digit becomes '_'.
std::string parameter_name(const std::string& text);
std::string csgray_binary();

}  // namespace csgray::test

// Skips the test, saying how to install openscad, when it does not run here.
#define CSGRAY_REQUIRE_OPENSCAD() \
    if (!::csgray::test::have_openscad()) GTEST_SKIP() << "openscad is not installed (apt-get install openscad)"
