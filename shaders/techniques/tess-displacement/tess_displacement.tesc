#version 400 core
// Tessellation displacement, control stage: every triangle split at the same level (a
// parameter), so the cost follows the level and nothing else.
layout(vertices = 3) out;

in vec3 c_position[];
in vec3 c_normal[];
in vec4 c_tangent[];
in vec2 c_uv[];
out vec3 e_position[];
out vec3 e_normal[];
out vec4 e_tangent[];
out vec2 e_uv[];

uniform float u_tess_level;

void main() {
  e_position[gl_InvocationID] = c_position[gl_InvocationID];
  e_normal[gl_InvocationID] = c_normal[gl_InvocationID];
  e_tangent[gl_InvocationID] = c_tangent[gl_InvocationID];
  e_uv[gl_InvocationID] = c_uv[gl_InvocationID];
  if (gl_InvocationID == 0) {
    gl_TessLevelInner[0] = u_tess_level;
    gl_TessLevelOuter[0] = u_tess_level;
    gl_TessLevelOuter[1] = u_tess_level;
    gl_TessLevelOuter[2] = u_tess_level;
  }
}
