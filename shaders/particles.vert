#version 330 core
// Flame particles (seed section 5.3.3.2): one camera-facing quad per particle, spanned by the
// camera's right and up vectors around the particle's centre.

uniform mat4 u_view_projection;
uniform vec3 u_camera_right;
uniform vec3 u_camera_up;
uniform float u_size_m;

in vec3 a_centre;
in vec2 a_corner;  // (-1 | 1, -1 | 1)
in float a_alpha;  // ParticleAlpha: fades at the end of life

out vec2 v_uv;
out float v_alpha;
out vec3 v_position;

void main() {
  vec3 p = a_centre + 0.5 * u_size_m * (a_corner.x * u_camera_right + a_corner.y * u_camera_up);
  v_uv = a_corner;
  v_alpha = a_alpha;
  v_position = p;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
