// What common/surface.vert hands the fragment stage, and the tangent frame built from it.
in vec3 v_world;
in vec3 v_object;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;

// Columns T, B, N (world space): tangent space to world. Orthonormalised per fragment, since
// interpolation shortens and skews the vertex frames.
mat3 tangentFrame() {
  vec3 N = normalize(v_normal);
  vec3 T = normalize(v_tangent.xyz - N * dot(N, v_tangent.xyz));
  vec3 B = cross(N, T) * v_tangent.w;
  return mat3(T, B, N);
}
