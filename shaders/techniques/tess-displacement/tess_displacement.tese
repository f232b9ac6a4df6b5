#version 400 core
// Tessellation displacement, evaluation stage: each generated vertex, placed on the patch
// curved by Phong tessellation, fetches the height map and moves along the normal exactly as
// displacement.vert does.
layout(triangles, equal_spacing, ccw) in;
#include "common/transforms.glsl"

in vec3 e_position[];
in vec3 e_normal[];
in vec4 e_tangent[];
in vec2 e_uv[];

uniform sampler2D u_height;
uniform float u_scale;
uniform float u_world_per_uv;
uniform float u_curve;

out vec3 v_world;
out vec3 v_object;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
  vec3 b = gl_TessCoord;
  vec3 p = b.x * e_position[0] + b.y * e_position[1] + b.z * e_position[2];
  // Phong tessellation (Boubekeur and Alexa 2008): the flat point projected onto each corner's
  // tangent plane, the projections blended by the same weights, so a patch of a curved mesh
  // bulges towards the surface its vertex normals describe; on a flat mesh every projection is
  // the point itself.
  vec3 curved = vec3(0.0);
  for (int i = 0; i < 3; ++i) {
    vec3 ni = normalize(e_normal[i]);
    curved += b[i] * (p - dot(p - e_position[i], ni) * ni);
  }
  p = mix(p, curved, u_curve);
  vec3 n = normalize(b.x * e_normal[0] + b.y * e_normal[1] + b.z * e_normal[2]);
  vec4 t = b.x * e_tangent[0] + b.y * e_tangent[1] + b.z * e_tangent[2];
  v_uv = b.x * e_uv[0] + b.y * e_uv[1] + b.z * e_uv[2];
  float h = textureLod(u_height, v_uv, 0.0).r;
  p -= n * (u_scale * u_world_per_uv * (1.0 - h));
  v_object = p;
  v_world = (u_model * vec4(p, 1.0)).xyz;
  v_normal = mat3(u_model) * n;
  v_tangent = vec4(mat3(u_model) * t.xyz, e_tangent[0].w);
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
