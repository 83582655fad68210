#version 330 core
// Flame particles (seed section 5.3.3.2): one quad per particle around its centre, facing the
// camera but stretched along the particle's flight (start to end, Algorithm 2): its long side
// follows the flight as seen from the camera, so that a flame bent by the ventilation leans with it.

uniform mat4 u_view_projection;
uniform vec3 u_camera_position;
uniform float u_size_m;

in vec3 a_centre;
in vec2 a_corner;    // (-1 | 1, -1 | 1)
in float a_alpha;    // ParticleAlpha: fades at the end of life
in vec3 a_direction; // unit, start to end

out vec2 v_uv;
out float v_alpha;
out vec3 v_position;

void main() {
  vec3 to_eye = normalize(u_camera_position - a_centre);
  // The flight across the line of sight; straight up when the flight is along it.
  vec3 along = a_direction - dot(a_direction, to_eye) * to_eye;
  along = dot(along, along) > 1e-4 ? normalize(along) : normalize(vec3(0.0, 0.0, 1.0) - to_eye.z * to_eye);
  vec3 across = normalize(cross(along, to_eye));
  vec3 p = a_centre + 0.5 * u_size_m * (a_corner.x * 0.7 * across + a_corner.y * 1.5 * along);
  v_uv = a_corner;
  v_alpha = a_alpha;
  v_position = p;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
