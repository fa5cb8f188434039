// The viewer's entry point, pasted after the shared kernel (gpu_renderer/viewer/CMakeLists.txt):
// one invocation per pixel, primary ray by core/camera.h's convention (row 0 at the top;
// perspective or orthographic), colour and lighting as core/render_frame.cpp's
// surface_base_color() and preview_shade(), the picked primitive tinted.
layout(local_size_x = 8, local_size_y = 8) in;

// Must match ViewPixel in gpu_renderer/view_trace.cpp.
struct ViewPixel {
    vec4 color_t;  // rgb shaded color, w eye-space depth along the view axis (CSG_INF: miss)
    uvec4 info;    // x primitive index (CSG_NONE: miss), y its input id
};
#ifdef CSG_VIEW_IMAGE
// Headless frames (gpu_renderer/gpu_frame_tracer.h, `bench --renderer gpu`): the finished image,
// RGBA8 per pixel (R in the low byte; A 255 on a surface, 0 on the background, which is painted
// as core/render_frame.cpp's background_row), so one read-back of 4 bytes a pixel is the frame.
layout(std430, binding = 6) writeonly buffer ViewImage { uint view_image[]; };
layout(location = 16) uniform vec3 u_background_top;     // 0..255, the first row
layout(location = 17) uniform vec3 u_background_bottom;  // the last row
#else
// The viewer: what the display pass and picking read (gpu_renderer/viewer/csg_view_pass.cpp).
layout(std430, binding = 6) writeonly buffer ViewPixels { ViewPixel view_pixels[]; };
#endif

layout(location = 0) uniform uvec2 u_size;
layout(location = 1) uniform vec3 u_eye;
layout(location = 2) uniform vec3 u_forward;   // unit
layout(location = 3) uniform vec3 u_right;     // unit right times tan(fov/2) * aspect
layout(location = 4) uniform vec3 u_up;        // unit up times tan(fov/2)
layout(location = 5) uniform uint u_max_iterations;
layout(location = 6) uniform uint u_highlight_id;  // input id of the picked primitive, CSG_NONE: none
layout(location = 7) uniform uint u_use_objects;   // 1 while objects move: trace the object level
// Orthographic when u_ortho_scale > 0: the eye-to-target distance d, which turns u_right and
// u_up into the view's half extents; the rays start u_ortho_backoff (100 d) behind the eye.
layout(location = 8) uniform float u_ortho_scale;
layout(location = 9) uniform float u_ortho_backoff;
layout(location = 10) uniform vec3 u_base;         // the look's base colour (core/color_scheme.h)
layout(location = 11) uniform vec3 u_cut;          // its cut colour
layout(location = 12) uniform uint u_look_flags;   // 1: cut faces in u_cut, 2: color() as given
layout(location = 13) uniform vec3 u_light;        // OpenSCAD's preview light (preview_light), unit

// CsgPrimitive.info.z bits, as core/color_scheme.h defines them.
#define VIEW_PRIM_FLAG_CUT 1u
#define VIEW_PRIM_FLAG_COLOR 2u

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= u_size.x || p.y >= u_size.y) return;
    float x = 2.0 * (float(p.x) + 0.5) / float(u_size.x) - 1.0;
    float y = 1.0 - 2.0 * (float(p.y) + 0.5) / float(u_size.y);
    bool ortho = u_ortho_scale > 0.0;
    vec3 dir = ortho ? u_forward : normalize(u_forward + x * u_right + y * u_up);
    vec3 origin = ortho ? u_eye + u_ortho_scale * (x * u_right + y * u_up) - u_ortho_backoff * u_forward : u_eye;
    CsgStats stats;
    CsgHit h = u_use_objects != 0u ? csg_trace_objects(origin, dir, 0.0, u_max_iterations, stats)
                                   : csg_trace(origin, dir, 0.0, 0u, u_max_iterations, stats);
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
        // Depth from the eye's plane in both projections (ortho: dir is u_forward).
        px.color_t = vec4(c, ortho ? h.t - u_ortho_backoff : h.t * dot(dir, u_forward));
        px.info = uvec4(h.leaf, prim.info.y, 0u, 0u);
    }
#ifdef CSG_VIEW_IMAGE
    // Rounded half up as lround does on the CPU side (packUnorm4x8's rounding is the driver's).
    uvec3 c8;
    uint alpha = 255u;
    if (h.leaf != CSG_NONE) {
        c8 = uvec3(clamp(px.color_t.rgb, 0.0, 1.0) * 255.0 + 0.5);
    } else {
        float t = u_size.y > 1u ? float(p.y) / float(u_size.y - 1u) : 0.0;
        c8 = uvec3(floor(u_background_top + (u_background_bottom - u_background_top) * t + 0.5));
        alpha = 0u;
    }
    view_image[p.y * u_size.x + p.x] = c8.r | (c8.g << 8) | (c8.b << 16) | (alpha << 24);
#else
    view_pixels[p.y * u_size.x + p.x] = px;
#endif
}
