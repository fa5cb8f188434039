#version 430 core
// Shows a frame the CPU tracer made (upscaled when it is a coarse one), background included, and
// writes its depth as the rasterizer would have, so the grid and axes drawn afterwards are
// occluded by the surface.
layout(binding = 0) uniform sampler2D u_color;  // rgb, rows top first
layout(binding = 1) uniform sampler2D u_depth;  // eye-space depth along the view axis; +inf: a miss
layout(location = 0) uniform vec2 u_viewport;
layout(location = 1) uniform vec2 u_depth_row;  // the projection's z row: z_clip = x * z_eye + y, w_clip = -z_eye
layout(location = 2) uniform uint u_ortho;      // 1: glOrtho's, w_clip = 1
out vec4 frag_color;

void main() {
    vec2 uv = gl_FragCoord.xy / u_viewport;
    uv.y = 1.0 - uv.y;  // gl_FragCoord has row 0 at the bottom
    float d = texture(u_depth, uv).r;
    if (isinf(d)) {
        // No model surface: the frame's own background (the look's gradient, `%` and `#` parts
        // composited over it) at the far plane, so the grid drawn afterwards still shows.
        gl_FragDepth = 1.0;
        frag_color = vec4(texture(u_color, uv).rgb, 1.0);
        return;
    }
    float z_eye = -d;
    float ndc = (u_depth_row.x * z_eye + u_depth_row.y) / (u_ortho != 0u ? 1.0 : -z_eye);
    gl_FragDepth = clamp(0.5 * ndc + 0.5, 0.0, 1.0);
    frag_color = vec4(texture(u_color, uv).rgb, 1.0);
}
