#version 330 core
// Smoke slices (seed section 5.3.2, Algorithm 1): each vertex carries the temperature and the
// extinction coefficient of the two keyframes around the playback time; they are interpolated
// here, every frame, by u_mix. u_offset_x moves a whole slice along the tunnel (the moving slice
// in front of the camera, section 5.3.5).

uniform mat4 u_view_projection;
uniform float u_mix;       // 0: the earlier keyframe, 1: the later one
uniform float u_offset_x;  // m along x; 0 for a slice in its own place

in vec3 a_position;
in float a_temp0;  // degC at the earlier keyframe
in float a_temp1;  // degC at the later keyframe
in float a_ext0;   // extinction coefficient K, 1/m, at the earlier keyframe
in float a_ext1;   // ... at the later one

out float v_temperature;
out float v_extinction;
out vec3 v_position;

void main() {
  v_temperature = mix(a_temp0, a_temp1, u_mix);
  v_extinction = max(mix(a_ext0, a_ext1, u_mix), 0.0);
  vec3 p = a_position + vec3(u_offset_x, 0.0, 0.0);
  v_position = p;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
