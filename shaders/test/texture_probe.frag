#version 330 core
// Test shader: one texture's base level across the viewport (v runs up the screen).
in vec2 v_uv;
uniform sampler2D u_texture;
out vec4 frag_color;

void main() { frag_color = textureLod(u_texture, v_uv, 0.0); }
