#version 430 core
// One rectangle (a 4-vertex strip from gl_VertexID), placed in pixels from the top left.
layout(location = 0) uniform vec4 u_rect;  // x, y, width, height in pixels, y down
layout(location = 1) uniform vec2 u_viewport;
out vec2 v_uv;

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    v_uv = corner;
    vec2 px = u_rect.xy + corner * u_rect.zw;
    gl_Position = vec4(2.0 * px.x / u_viewport.x - 1.0, 1.0 - 2.0 * px.y / u_viewport.y, 0.0, 1.0);
}
