// GLSL side of the shared kernel's shims (the C++ side is glsl_shim.h): precision, parameter
// passing, scene access through shader storage buffers, and the fixed-size traversal stack.
// A shader is assembled as: #version, the files of kernel_files.cmake in its order (this one
// first), then its own main().
#define real float
#define CSG_REAL_EPSILON 1.1920929e-7  // float's machine epsilon: stops the torus root refinement
#define CSG_INOUT(T) inout T
#define CSG_CTX_PARAM
#define CSG_CTX_ARG
#define CSG_NODE(i) csg_nodes[i]
#define CSG_PRIM(i) csg_prims[i]
#define CSG_PLANE(i) csg_planes[i]
#define CSG_VERTEX(i) csg_vertices[i]
#define CSG_TRIANGLE(i) csg_triangles[i]
#define CSG_BVH(i) csg_bvh[i]
#define CSG_OBJECT_NODE(i) csg_object_nodes[i]
#define CSG_OBJECT(i) csg_objects[i]
#ifndef CSG_MAX_STACK
#define CSG_MAX_STACK 64
#endif
#define CSG_STACK_DECL CsgFrame stack[CSG_MAX_STACK]
// The covered-stretch walk is off in GLSL for now (csg_traversal.glsl.h says why).
#define CSG_COVER_WALK false
#define CSG_STACK_CAPACITY CSG_MAX_STACK
// csg_trace's stack is its own local array: helpers see no frames (csg_chain_cover).
#define CSG_FRAME_NODE(i) 0u
#define CSG_FRAME_STATE(i) CSG_NONE
#define CSG_NOINLINE
#define CSG_ARRAY_BEGIN(T, N) T[N](
#define CSG_ARRAY_END )
