// The viewer's entry point, pasted after the shared kernel (gpu_renderer/viewer/CMakeLists.txt):
// one invocation per pixel, primary ray by core/camera.h's convention (row 0 at the top),
// colour and lighting as core/render_frame.cpp's surface_base_color() and preview_shade(), the picked
// primitive tinted.
layout(local_size_x = 8, local_size_y = 8) in;

// Must match ViewPixel in gpu_renderer/viewer/csg_view_pass.cpp.
struct ViewPixel {
    vec4 color_t;  // rgb shaded color, w eye-space depth along the view axis (CSG_INF: miss)
    uvec4 info;    // x primitive index (CSG_NONE: miss), y its input id
};
layout(std430, binding = 6) writeonly buffer ViewPixels { ViewPixel view_pixels[]; };

layout(location = 0) uniform uvec2 u_size;
layout(location = 1) uniform vec3 u_eye;
layout(location = 2) uniform vec3 u_forward;   // unit
layout(location = 3) uniform vec3 u_right;     // unit right times tan(fov/2) * aspect
layout(location = 4) uniform vec3 u_up;        // unit up times tan(fov/2)
layout(location = 5) uniform uint u_max_iterations;
layout(location = 6) uniform uint u_highlight_id;  // input id of the picked primitive, CSG_NONE: none
layout(location = 7) uniform uint u_use_objects;   // 1 while objects move: trace the object level
layout(location = 8) uniform vec3 u_base;          // the look's base colour (core/color_scheme.h)
layout(location = 9) uniform vec3 u_cut;           // its cut colour
layout(location = 10) uniform uint u_look_flags;   // 1: cut faces in u_cut, 2: color() as given
layout(location = 11) uniform vec3 u_light;        // OpenSCAD's preview light (preview_light), unit

// CsgPrimitive.info.z bits, as core/color_scheme.h defines them.
#define VIEW_PRIM_FLAG_CUT 1u
#define VIEW_PRIM_FLAG_COLOR 2u

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= u_size.x || p.y >= u_size.y) return;
    float x = 2.0 * (float(p.x) + 0.5) / float(u_size.x) - 1.0;
    float y = 1.0 - 2.0 * (float(p.y) + 0.5) / float(u_size.y);
    vec3 dir = normalize(u_forward + x * u_right + y * u_up);
    CsgStats stats;
    CsgHit h = u_use_objects != 0u ? csg_trace_objects(u_eye, dir, 0.0, u_max_iterations, stats)
                                   : csg_trace(u_eye, dir, 0.0, 0u, u_max_iterations, stats);
    ViewPixel px;
    px.color_t = vec4(0.0, 0.0, 0.0, CSG_INF);
    px.info = uvec4(CSG_NONE, CSG_NONE, 0u, 0u);
    if (h.leaf != CSG_NONE) {
        CsgPrimitive prim = csg_prims[h.leaf];
        vec3 base = (u_look_flags & 2u) != 0u && (prim.info.z & VIEW_PRIM_FLAG_COLOR) != 0u ? prim.color.rgb
                    : (u_look_flags & 1u) != 0u && (prim.info.z & VIEW_PRIM_FLAG_CUT) != 0u  ? u_cut
                                                                                            : u_base;
        vec3 c = min(base * (0.2 + abs(dot(normalize(h.n), u_light))), vec3(1.0));
        if (prim.info.y == u_highlight_id) c = mix(c, vec3(1.0, 0.35, 0.65), 0.6);
        px.color_t = vec4(c, h.t * dot(dir, u_forward));
        px.info = uvec4(h.leaf, prim.info.y, 0u, 0u);
    }
    view_pixels[p.y * u_size.x + p.x] = px;
}
