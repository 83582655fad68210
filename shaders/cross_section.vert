#version 330 core
// A cross-section plane: the field's value (and its error estimate, for the hatching) at the two
// keyframes around the playback time, mixed per vertex by u_mix (like the smoke).

uniform mat4 u_view_projection;
uniform float u_mix;

in vec3 a_position;
in float a_value0;
in float a_value1;
in float a_error0;
in float a_error1;
in float a_nearest;  // m to the nearest live sensor; < 0 unknown

out float v_value;
out float v_error;
out float v_nearest;

void main() {
  v_value = mix(a_value0, a_value1, u_mix);
  v_error = mix(a_error0, a_error1, u_mix);
  v_nearest = a_nearest;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
