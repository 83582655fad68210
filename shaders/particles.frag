#version 330 core
// A flame particle's procedural fire texture: a hot yellow-white core fading to red at the rim,
// broken up by moving noise, faded near the walls, road and ceiling (seed section 5.3.6).

uniform float u_time_s;
uniform vec3 u_tunnel_size;  // length (x), width (y), height (z), m

in vec2 v_uv;
in float v_alpha;
in vec3 v_position;

out vec4 o_colour;

#include "noise.glsl"

void main() {
  float r = length(v_uv);
  if (r >= 1.0 || v_alpha <= 0.0) discard;
  float n = Noise(v_uv * 2.5 + vec2(v_position.x, v_position.z - 3.0 * u_time_s));
  float core = (1.0 - r) * (0.6 + 0.8 * n);
  vec3 colour = mix(vec3(0.9, 0.2, 0.02), vec3(1.0, 0.9, 0.5), clamp(core * 1.4, 0.0, 1.0));
  float edge = smoothstep(0.0, 0.4, 0.5 * u_tunnel_size.y - abs(v_position.y)) *
               smoothstep(0.0, 0.2, v_position.z) * smoothstep(0.0, 0.4, u_tunnel_size.z - v_position.z);
  float alpha = clamp(core * 1.6, 0.0, 1.0) * v_alpha * edge;
  if (alpha < 0.004) discard;
  o_colour = vec4(colour, alpha);
}
