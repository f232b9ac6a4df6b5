#version 330 core
// Test shader: the attribute the vertex stage chose, as the colour.
in vec3 v_value;
out vec4 frag_color;

void main() { frag_color = vec4(v_value, 1.0); }
