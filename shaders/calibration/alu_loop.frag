#version 330 core
// The timer-trust workload: a uniform-bound ALU loop per fragment, no texture traffic, so its
// cost scales with u_iterations and nothing else. The result feeds the colour so that no
// compiler can drop the loop.
uniform int u_iterations;
out vec4 frag_color;

void main() {
  vec2 p = gl_FragCoord.xy * 0.001;
  vec4 v = vec4(p, p.yx + 0.5);
  for (int i = 0; i < u_iterations; ++i) {
    v = fract(v * 1.6180339 + v.yzwx * 0.3183099 + 0.1234567);
  }
  frag_color = vec4(v.rgb, 1.0);
}
