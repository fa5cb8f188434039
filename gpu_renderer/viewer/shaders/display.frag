#version 430 core
// Shows the traced pixels and writes their depth as the rasterizer would have, so ordinary GL
// geometry (grid, axes) drawn afterwards with the same projection is occluded correctly.
struct ViewPixel {
    vec4 color_t;
    uvec4 info;
};
layout(std430, binding = 6) readonly buffer ViewPixels { ViewPixel view_pixels[]; };
layout(location = 0) uniform uvec2 u_size;
layout(location = 1) uniform vec2 u_depth;  // the projection's z row: z_clip = x * z_eye + y, w_clip = -z_eye
layout(location = 2) uniform uint u_ortho;  // 1: glOrtho's, w_clip = 1
out vec4 frag_color;

void main() {
    uvec2 p = uvec2(gl_FragCoord.xy);
    // gl_FragCoord has row 0 at the bottom, the traced image at the top.
    ViewPixel px = view_pixels[(u_size.y - 1u - p.y) * u_size.x + p.x];
    if (px.info.x == 0xffffffffu) discard;  // a miss: the background (and grid) stay
    float z_eye = -px.color_t.w;
    float ndc = (u_depth.x * z_eye + u_depth.y) / (u_ortho != 0u ? 1.0 : -z_eye);
    gl_FragDepth = clamp(0.5 * ndc + 0.5, 0.0, 1.0);
    frag_color = vec4(px.color_t.rgb, 1.0);
}
