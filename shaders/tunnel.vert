#version 330 core
// Tunnel surfaces and the fire box: passes the world-space position and normal on, so that the
// fragment stage can texture procedurally in metres and light per fragment. With TS_VERTEX_LIGHT
// (the tunnel on the fast path) it also lights the vertex (tunnel_light.glsl), for the fragment
// stage to interpolate: the tunnel mesh is then graded finely enough near the camera.

#ifdef TS_VERTEX_LIGHT
#include "tunnel_light.glsl"
out vec3 v_light;
#endif

uniform mat4 u_view_projection;

in vec3 a_position;
in vec3 a_normal;
in float a_surface;  // 0 road, 1 wall, 2 ceiling, 3 fire box side, 4 fire box top

out vec3 v_position;
out vec3 v_normal;
flat out int v_surface;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_surface = int(a_surface + 0.5);
#ifdef TS_VERTEX_LIGHT
  v_light = TunnelLight(a_position, normalize(a_normal));
#endif
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
