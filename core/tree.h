// csgray's internal CSG tree, as importers produce it: n-ary operations over primitive leaves,
// stored in index-addressed arrays (no owning pointers), so a million-deep tree is built,
// walked and destroyed without recursion.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/status.h"

namespace csgray {

// The closed set of primitive kinds, each defined in its own local frame; the leaf's
// `transform` places it in the world.
enum class PrimitiveKind : uint32_t {
    Box = 0,               // the unit cube [0,1]^3
    Sphere = 1,            // the unit ball at the origin
    Cone = 2,              // frustum 0<=z<=1, radius cone_r0 at z=0, cone_r1 at z=1 (an apex when 0)
    ConvexPolyhedron = 3,  // intersection of half-spaces, tree.polyhedra[shape]
    Mesh = 4,              // closed, consistently outward-oriented triangle mesh, tree.meshes[shape]
    Torus = 5,             // ring of major radius 1 around the z axis, centred at the origin, tube
                           // radius torus_minor in (0,1] (1 = the horn torus, closed hole)
};
const char* to_string(PrimitiveKind kind);

struct Color {
    float r = 249 / 255.f, g = 215 / 255.f, b = 44 / 255.f, a = 1.f;  // OpenSCAD's default yellow
};

struct Plane {
    Vec3 normal;  // outward, unit length
    double offset = 0;  // points x inside satisfy dot(normal, x) <= offset
};

struct ConvexPolyhedron {
    std::vector<Plane> planes;
    std::vector<Vec3> vertices;  // kept for bounds and for exporting
    // Optional: the faces as outward triangles over `vertices`, when the producer had them (a
    // polyhedron() or OpenSCAD's facets). The tracers use them for polyhedra of many planes;
    // rebuilding faces from the planes is ambiguous once nearly coplanar faces meet.
    std::vector<std::array<uint32_t, 3>> triangles;
};

struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
    // One colour per triangle (a FreeCAD face's DiffuseColor), or empty: every triangle takes its
    // primitive's colour. A mesh shared by several leaves colours them all alike.
    std::vector<Color> triangle_colors;
};

struct Primitive {
    PrimitiveKind kind = PrimitiveKind::Box;
    Affine transform;          // local -> world; must be invertible
    double cone_r0 = 1, cone_r1 = 1;  // Cone only; both in [0,1], at least one equal to 1
    double torus_minor = 0.25;        // Torus only: tube radius relative to the major radius 1, in (0,1]
    uint32_t shape = kNoIndex;        // ConvexPolyhedron / Mesh: index into Tree::polyhedra / meshes
    Color color;
    bool has_color = false;  // false: the renderer's default color
    SourceLocation where;    // provenance: file:line:col, or an object name
    uint32_t input_index = 0;  // order in the input file, first primitive = 0: the id renderers report
};

enum class NodeKind : uint32_t { Leaf = 0, Union = 1, Intersection = 2, Difference = 3 };
const char* to_string(NodeKind kind);

struct TreeNode {
    NodeKind kind = NodeKind::Leaf;
    uint32_t primitive = kNoIndex;   // Leaf: index into Tree::primitives
    std::vector<uint32_t> children;  // operations: at least one; Difference = first minus the rest
};

// Invariant (importers establish it): every operation has >= 1 child, every index is in range,
// children form a tree under `root`. An empty model has root == kNoIndex.
struct Tree {
    std::vector<Primitive> primitives;
    std::vector<TreeNode> nodes;
    std::vector<ConvexPolyhedron> polyhedra;
    std::vector<TriangleMesh> meshes;
    uint32_t root = kNoIndex;

    bool empty() const { return root == kNoIndex; }
    uint32_t add_leaf(Primitive p);
    uint32_t add_operation(NodeKind kind, std::vector<uint32_t> children);
};

// World-space axis-aligned bounds of one primitive (exact for box, sphere, cone, torus; vertex
// hull for polyhedra and meshes).
Box primitive_bounds(const Tree& tree, const Primitive& p);

}  // namespace csgray
