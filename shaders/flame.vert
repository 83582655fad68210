#version 330 core
// Flames on the smoke slices (flame.frag): the slices' own meshes, of which only the position
// and the two keyframes' temperatures are read.

#include "burning.glsl"

uniform mat4 u_view_projection;
uniform float u_mix;       // 0: the earlier keyframe, 1: the later one
uniform float u_offset_x;  // m along x; 0 for a slice in its own place

in vec3 a_position;
in float a_temp0;  // degC at the earlier keyframe
in float a_temp1;  // degC at the later keyframe

out float v_temperature;  // degC, as burning counts it (burning.glsl)
out vec3 v_position;

void main() {
  vec3 p = a_position + vec3(u_offset_x, 0.0, 0.0);
  v_temperature = BurningTemperature(p, mix(a_temp0, a_temp1, u_mix));
  v_position = p;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
