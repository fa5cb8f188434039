// C++ side of the GLSL-compatible subset the shared kernel (*.glsl.h) is written in.
// GLSL has vec3/uvec4/inout/min/max built in; here they are small value types in
// namespace csgray::kernel. Computation runs in double on the CPU (the reference) and in float on
// the GPU: `real` is the one name for both. Storage types (vec4, uvec4) are 32-bit on both sides,
// so the flat arrays upload to shader storage buffers byte for byte.
#pragma once
#include <cmath>
#include <cstdint>

namespace csgray::kernel {

using uint = std::uint32_t;
using real = double;
#define CSG_REAL_EPSILON 2.220446049250313e-16  // double's machine epsilon: stops the torus root refinement

struct vec3 {
    real x = 0, y = 0, z = 0;
    vec3() = default;
    explicit vec3(real s) : x(s), y(s), z(s) {}
    vec3(real a, real b, real c) : x(a), y(b), z(c) {}
};
inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator-(vec3 a) { return {-a.x, -a.y, -a.z}; }
inline vec3 operator*(vec3 a, vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline vec3 operator*(vec3 a, real s) { return {a.x * s, a.y * s, a.z * s}; }
inline vec3 operator*(real s, vec3 a) { return a * s; }
inline vec3 operator/(vec3 a, real s) { return {a.x / s, a.y / s, a.z / s}; }
inline real dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline vec3 cross(vec3 a, vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline real length(vec3 a) { return std::sqrt(dot(a, a)); }
inline vec3 normalize(vec3 a) { return a / length(a); }
inline real min(real a, real b) { return a < b ? a : b; }
inline real max(real a, real b) { return a > b ? a : b; }
inline uint min(uint a, uint b) { return a < b ? a : b; }
inline uint max(uint a, uint b) { return a > b ? a : b; }
inline vec3 min(vec3 a, vec3 b) { return {min(a.x, b.x), min(a.y, b.y), min(a.z, b.z)}; }
inline vec3 max(vec3 a, vec3 b) { return {max(a.x, b.x), max(a.y, b.y), max(a.z, b.z)}; }
inline real abs(real a) { return std::fabs(a); }
inline real sqrt(real a) { return std::sqrt(a); }
inline real pow(real a, real b) { return std::pow(a, b); }

struct vec4 {
    float x = 0, y = 0, z = 0, w = 0;
};
struct uvec4 {
    uint x = 0, y = 0, z = 0, w = 0;
};

}  // namespace csgray::kernel

// Parameter passing: GLSL has `inout`, C++ has references.
#define CSG_INOUT(T) T&
// Scene access: GLSL reads global shader storage buffers; C++ passes a view of the flat arrays.
#define CSG_CTX_PARAM const CsgSceneView &ctx,
#define CSG_CTX_ARG ctx,
#define CSG_NODE(i) ctx.nodes[i]
#define CSG_PRIM(i) ctx.prims[i]
#define CSG_PLANE(i) ctx.planes[i]
#define CSG_VERTEX(i) ctx.vertices[i]
#define CSG_TRIANGLE(i) ctx.triangles[i]
#define CSG_BVH(i) ctx.bvh[i]
#define CSG_OBJECT_NODE(i) ctx.object_nodes[i]
#define CSG_OBJECT(i) ctx.objects[i]
// The traversal stack: GLSL declares a fixed local array; the CPU reference sizes it per tree.
#define CSG_STACK_DECL CsgFrame *stack = ctx.stack
#define CSG_STACK_CAPACITY ctx.stack_capacity
// A rarely taken, large function kept out of its caller's loop (its registers and code would
// slow every step of the automaton); GLSL has no such hint.
// The traversal stack's frames, for the covered-stretch walk's chain (csg_traversal.glsl.h).
#define CSG_FRAME_NODE(i) ctx.stack[i].node
#define CSG_FRAME_STATE(i) ctx.stack[i].state
#define CSG_NOINLINE __attribute__((noinline))
#define CSG_ARRAY_BEGIN(T, N) {
#define CSG_ARRAY_END }
