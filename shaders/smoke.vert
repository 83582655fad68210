#version 330 core
// Smoke slices (seed section 5.3.2, Algorithm 1): each vertex carries the temperatures of the two
// keyframes around the playback time; they are interpolated here, every frame, by u_mix.

uniform mat4 u_view_projection;
uniform float u_mix;  // 0: the earlier keyframe, 1: the later one

in vec3 a_position;
in float a_temp0;  // degC at the earlier keyframe
in float a_temp1;  // degC at the later keyframe

out float v_temperature;
out vec3 v_position;

void main() {
  v_temperature = mix(a_temp0, a_temp1, u_mix);
  v_position = a_position;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
