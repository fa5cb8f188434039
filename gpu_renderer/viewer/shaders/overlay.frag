#version 430 core
// The overlay's text image (RGBA, rows top first), blended over the frame.
layout(binding = 0) uniform sampler2D u_text;
in vec2 v_uv;
out vec4 frag_color;

void main() { frag_color = texture(u_text, v_uv); }
