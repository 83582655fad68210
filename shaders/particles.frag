#version 330 core
// A flame particle's procedural fire texture, emissive (drawn with Blend::kGlow: it adds light, as
// the flame slices do): a yellow-white core fading to red at the rim, narrower towards its tip,
// broken up by noise that rises along it; faded near the walls, road and ceiling (seed section
// 5.3.6) and with the fire's flicker.

uniform float u_time_s;
uniform vec3 u_tunnel_size;  // length (x), width (y), height (z), m
uniform float u_size_m;
uniform float u_emission;    // 0 .. 1, the fire's flicker

in vec2 v_uv;
in float v_alpha;
in vec3 v_position;

out vec4 o_colour;

#include "noise.glsl"

void main() {
  // A teardrop: wide at the base (v = -1), narrow at the tip (v = 1).
  float width = mix(1.0, 0.35, 0.5 + 0.5 * v_uv.y);
  float r = length(vec2(v_uv.x / width, v_uv.y));
  if (r >= 1.0 || v_alpha <= 0.0) discard;
  float n = Noise(vec2(v_uv.x * 2.0 + v_position.x * 3.0, v_uv.y * 2.5 - 4.0 * u_time_s));
  float core = (1.0 - r) * (0.55 + 0.9 * n);
  // Green and blue well under red, and each particle adding only 0.15 of its colour: a few
  // hundred overlap at the fire, and more would add up to white.
  vec3 colour = mix(vec3(0.8, 0.16, 0.02), vec3(1.0, 0.55, 0.1), clamp(core * 1.5, 0.0, 1.0));
  float fade = max(0.3 * u_size_m, 0.01);
  float edge = smoothstep(0.0, fade, 0.5 * u_tunnel_size.y - abs(v_position.y)) *
               smoothstep(0.0, 0.3 * fade, v_position.z) * smoothstep(0.0, fade, u_tunnel_size.z - v_position.z);
  float alpha = clamp(core * 1.4, 0.0, 1.0) * v_alpha * edge * u_emission * 0.15;
  if (alpha < 0.004) discard;
  o_colour = vec4(colour * alpha, 0.5 * alpha);  // premultiplied light (Blend::kGlow)
}
