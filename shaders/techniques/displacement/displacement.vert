#version 330 core
// Vertex displacement (thesis 3.6): the vertex stage fetches the height map and moves the
// vertex along its normal. The polygon is the top of the relief: P' = P - N * s * W * (1 - h),
// s the depth in UV units and W the mesh's world units per UV unit, so the geometry matches what
// the per-pixel techniques trace.
#include "common/vertex_inputs.glsl"
#include "common/transforms.glsl"

uniform sampler2D u_height;
uniform float u_scale;
uniform float u_world_per_uv;

out vec3 v_world;
out vec3 v_object;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
  float h = textureLod(u_height, a_uv, 0.0).r;
  vec3 p = a_position - a_normal * (u_scale * u_world_per_uv * (1.0 - h));
  v_object = p;
  v_world = (u_model * vec4(p, 1.0)).xyz;
  v_normal = mat3(u_model) * a_normal;
  v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
  v_uv = a_uv;
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
