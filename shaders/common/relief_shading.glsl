// How every height-field technique shades the point it found: albedo and normal map at the
// found UV (with the gradients of the original UV, taken before any loop), Phong in tangent
// space.
uniform sampler2D u_albedo;

vec3 shadeFound(vec2 uv, vec2 dx, vec2 dy, vec3 V, vec3 L, float shadow) {
  vec3 albedo = textureGrad(u_albedo, uv, dx, dy).rgb;
  return phong(albedo, mappedNormalGrad(uv, dx, dy), L, V, shadow);
}
