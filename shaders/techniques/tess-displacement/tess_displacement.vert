#version 400 core
// Tessellation displacement, vertex stage: the patch corners pass on in object space.
#include "common/vertex_inputs.glsl"

out vec3 c_position;
out vec3 c_normal;
out vec4 c_tangent;
out vec2 c_uv;

void main() {
  c_position = a_position;
  c_normal = a_normal;
  c_tangent = a_tangent;
  c_uv = a_uv;
}
