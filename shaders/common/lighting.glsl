// The lighting model every technique shares (thesis 3.1, eq. 1-6): one directional light,
//   I = ka*C + kd*C*max(N.L, 0) + ks*max(R.V, 0)^n,  R = 2N(N.L) - L.
uniform vec3 u_eye;        // world-space camera position
uniform vec3 u_light_dir;  // world-space unit vector towards the light

const float kAmbient = 0.15;
const float kDiffuse = 0.85;
const float kSpecular = 0.25;
const float kShininess = 32.0;

// N, L, V unit, in any one space. `shadow` scales the direct terms (1 = lit).
vec3 phong(vec3 albedo, vec3 N, vec3 L, vec3 V, float shadow) {
  float nl = max(dot(N, L), 0.0);
  vec3 R = 2.0 * N * dot(N, L) - L;
  float spec = nl > 0.0 ? pow(max(dot(R, V), 0.0), kShininess) : 0.0;
  return kAmbient * albedo + shadow * (kDiffuse * albedo * nl + vec3(kSpecular * spec));
}
