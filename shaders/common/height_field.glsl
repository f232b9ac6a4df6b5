// The height-field techniques' shared inputs. Heights h in [0, 1], white = high; the polygon is
// the top of the relief and depth d = 1 - h goes below it. u_scale is the depth of the relief in
// UV units, so a ray in tangent space with view vector V (surface to eye, V.z > 0) moves
// -u_scale * V.xy / V.z in UV per unit of depth.
uniform sampler2D u_height;      // R16: h
uniform sampler2D u_normal_map;  // RGBA8: tangent-space normal * 0.5 + 0.5, alpha h
uniform float u_scale;
uniform float u_bias;            // plain parallax's offset bias, a fraction of u_scale (thesis: -1/2)

// The normal map's normal in tangent space.
vec3 mappedNormal(vec2 uv) { return normalize(texture(u_normal_map, uv).xyz * 2.0 - 1.0); }
vec3 mappedNormalGrad(vec2 uv, vec2 dx, vec2 dy) {
  return normalize(textureGrad(u_normal_map, uv, dx, dy).xyz * 2.0 - 1.0);
}

// UV offset per unit of depth along the view ray into the surface.
vec2 depthToUv(vec3 V) { return -u_scale * V.xy / V.z; }
