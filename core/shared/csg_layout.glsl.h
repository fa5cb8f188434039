// The flat scene layout shared by the C++ tracers and the GLSL tracer (GLSL-compatible C subset:
// see glsl_shim.h). Every stored struct is a whole number of 16-byte vec4/uvec4 members, so the
// std430 layout in GLSL equals the C++ layout and arrays upload as they are.

// Node kinds; operations first so `kind < CSG_LEAF` tests for an operation.
#define CSG_UNION 0u
#define CSG_INTERSECTION 1u
#define CSG_DIFFERENCE 2u
#define CSG_LEAF 3u

#define CSG_PRIM_BOX 0u
#define CSG_PRIM_SPHERE 1u
#define CSG_PRIM_CONE 2u
#define CSG_PRIM_CONVEX 3u
#define CSG_PRIM_MESH 4u
#define CSG_PRIM_TORUS 5u

#define CSG_NONE 0xffffffffu
#define CSG_INF 1e30

// Nodes in pre-order; node 0 is the root. Bounds are Cameron's: union merges, intersection
// overlaps, difference keeps the left box. Stored rounded outward.
struct CsgNode {
    vec4 box_min;  // xyz; w unused
    vec4 box_max;  // xyz; w unused
    uvec4 info;    // x: kind, y: left child (operation) or primitive index (leaf), z: right child
};

struct CsgPrimitive {
    vec4 world_to_local[3];  // rows of the inverse affine map; its 3x3 transposed maps normals out
    vec4 params;  // cone: x = radius at z=0, y = radius at z=1; torus: x = tube radius (local frame, see core/tree.h)
    vec4 color;   // rgba
    uvec4 info;   // x: kind (CSG_PRIM_*), y: leaf id (the input order of the primitive)
    uvec4 shape;  // convex: x first plane, y plane count; mesh: x BVH root, y first triangle, z count
};

// Mesh BVH node: leaves hold a triangle range, inner nodes their two children.
struct CsgBvhNode {
    vec4 box_min;  // xyz
    vec4 box_max;  // xyz
    uvec4 info;    // x: 1 leaf / 0 inner; leaf: y first triangle, z count; inner: y left, z right
};

// A moving object of a multi-object scene, for tracers that walk their own top level (the GPU):
// the object BVH is made of CsgBvhNode whose leaves index CsgObject ranges.
struct CsgObject {
    vec4 to_object[3];  // rows of world -> object; its 3x3 transposed maps normals out
    uvec4 info;         // x: the object's root node
};

// A hit as the state machine sees it. `enter` is the Enter/Exit classification, carried
// explicitly instead of re-derived from sign(dot(n, dir)), which is unreliable at grazing angles;
// FlipR negates both.
struct CsgHit {
    real t;
    vec3 n;      // world-space normal, not normalised
    uint leaf;   // primitive index, CSG_NONE for a miss
    uint enter;  // 1: the ray enters the solid here, 0: it exits
    uint face;   // mesh: the triangle's index in its TriangleMesh (its uvec4's w); else CSG_NONE
};

// One traversal stack frame: an operation node waiting for a child's hit.
struct CsgFrame {
    uint node;
    uint state;  // CSG_WAIT_* below
    real tmin;   // the node's own start, needed to send the ray down the right child
    CsgHit saved;  // the other child's hit, kept while this child is evaluated
};

struct CsgStats {
    uint iterations;  // automaton steps for this ray
    uint max_depth;   // deepest stack use for this ray
    uint aborted;     // 1 when the iteration bound or the stack capacity stopped the ray
};
