#version 330 core
// Test shader: every fragment the colour the test sets.
uniform vec4 u_color;
out vec4 frag_color;

void main() { frag_color = u_color; }
