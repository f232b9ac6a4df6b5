#version 330 core
// Gouraud: interpolated per-vertex lighting times the albedo.
in vec2 v_uv;
in float v_diffuse;
in float v_specular;
uniform sampler2D u_albedo;
out vec4 frag_color;

void main() { frag_color = vec4(texture(u_albedo, v_uv).rgb * v_diffuse + vec3(v_specular), 1.0); }
