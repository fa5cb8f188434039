// The headless tracer's entry point, pasted after the shared kernel (see gpu_renderer/CMakeLists.txt):
// one invocation per ray of a batch, the whole tree from node 0 (or, once objects have moved, the
// object level), one result per ray.
// CSG_MAX_STACK is defined per scene by the host (gpu_renderer/kernel_source.cpp).
layout(local_size_x = 64) in;

// Must match GpuRay / GpuResult in gpu_renderer/trace_buffers.h (std430: two 16-byte members each).
struct GpuRay {
    vec4 origin_tmin;  // xyz origin, w tmin
    vec4 direction;    // xyz direction (not necessarily unit), w unused
};
struct GpuResult {
    vec4 t_normal;  // x t (CSG_INF for a miss), yzw world normal, not normalised
    uvec4 info;     // x leaf (CSG_NONE for a miss), y face (CsgHit.face), z iterations,
                    // w max stack depth, its top bit set when the ray was aborted
};
layout(std430, binding = 6) readonly buffer GpuRays { GpuRay gpu_rays[]; };
layout(std430, binding = 7) writeonly buffer GpuResults { GpuResult gpu_results[]; };

layout(location = 0) uniform uint u_ray_count;       // the batch may not fill the last work group
layout(location = 1) uniform uint u_max_iterations;  // RendererOptions::max_iterations or the default
layout(location = 2) uniform uint u_use_objects;     // 1 once objects moved: trace the object level

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_ray_count) return;
    GpuRay ray = gpu_rays[i];
    CsgStats stats;
    CsgHit h = u_use_objects != 0u
        ? csg_trace_objects(ray.origin_tmin.xyz, ray.direction.xyz, ray.origin_tmin.w, u_max_iterations, stats)
        : csg_trace(ray.origin_tmin.xyz, ray.direction.xyz, ray.origin_tmin.w, 0u, u_max_iterations, stats);
    GpuResult r;
    r.t_normal = vec4(h.t, h.n);
    r.info = uvec4(h.leaf, h.face, stats.iterations, stats.max_depth | (stats.aborted != 0u ? 0x80000000u : 0u));
    gpu_results[i] = r;
}
