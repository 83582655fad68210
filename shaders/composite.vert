#version 330 core
// The volume layer's composite: one triangle that covers the whole viewport (a_position in
// clip space, -1 .. 3), with the layer's texture coordinates.

in vec2 a_position;

out vec2 v_uv;

void main() {
  v_uv = 0.5 * a_position + 0.5;
  gl_Position = vec4(a_position, 0.0, 1.0);
}
