// The flat scene as shader storage buffers, binding points 0-5, in FlatScene's array order;
// 8-9: the top level over moving objects (csg_objects.glsl.h). 6-7 belong to each shader's main.
layout(std430, binding = 0) readonly buffer CsgNodes { CsgNode csg_nodes[]; };
layout(std430, binding = 1) readonly buffer CsgPrims { CsgPrimitive csg_prims[]; };
layout(std430, binding = 2) readonly buffer CsgPlanes { vec4 csg_planes[]; };
layout(std430, binding = 3) readonly buffer CsgVertices { vec4 csg_vertices[]; };
layout(std430, binding = 4) readonly buffer CsgTriangles { uvec4 csg_triangles[]; };
layout(std430, binding = 5) readonly buffer CsgBvh { CsgBvhNode csg_bvh[]; };
layout(std430, binding = 8) readonly buffer CsgObjectNodes { CsgBvhNode csg_object_nodes[]; };
layout(std430, binding = 9) readonly buffer CsgObjects { CsgObject csg_objects[]; };
// The scene's flush tolerance (core/flush_tolerance.h, a world distance: crossings of two
// operands closer than it are one event). Location 15, clear of every main's own uniforms; the
// host sets it from the scene it traces (gpu_renderer.cpp, viewer/csg_view_pass.cpp).
layout(location = 15) uniform float csg_flush_tolerance;
#define CSG_FLUSH_TOLERANCE csg_flush_tolerance
