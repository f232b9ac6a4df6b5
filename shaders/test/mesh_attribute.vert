#version 330 core
// Test shader: the mesh layout of gpu_mesh.hpp, drawn from straight above (orthographic, XZ
// plane to the screen with -Z up), passing one attribute on to be written as a colour.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent;
layout(location = 3) in vec2 a_uv;
uniform int u_attribute;  // 0 normal, 1 tangent, 2 uv
out vec3 v_value;

void main() {
  v_value = u_attribute == 0 ? a_normal * 0.5 + 0.5
          : u_attribute == 1 ? a_tangent.xyz * 0.5 + 0.5
                             : vec3(a_uv, a_tangent.w);
  gl_Position = vec4(a_position.x, -a_position.z, 0.0, 1.0);
}
