#version 330 core
// Test shader: one triangle in clip space from gl_VertexID, at the positions the GL tests probe.
void main() {
  const vec2 corners[3] = vec2[3](vec2(-0.5, -0.5), vec2(0.5, -0.5), vec2(0.0, 0.5));
  gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
