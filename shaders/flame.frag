#version 330 core
// Flames on the smoke slices (seed section 5.3.3.1): where a slice's gas is above the fire
// threshold it glows, drawn in a pass of its own that adds light (Blend::kGlow), so that the
// flames emit light instead of covering what is behind them like smoke. An animated, marbled
// texture breaks the burning region into tongues: it scrolls upward (the flames rise) and sways
// sideways with a sine (section 5.3.3.1's s- and t-axis animation); hotter gas burns over more of
// it and whiter. Faded where the slice meets the walls, road and ceiling (section 5.3.6).

uniform float u_fire_temperature_c;
uniform float u_display_max_c;
uniform float u_slice_spacing;  // m: the slab each slice stands for
uniform float u_depth_scale;    // 1, or the moving slice's share of its slab (section 5.3.5)
uniform vec3 u_tunnel_size;     // length (x), width (y), height (z), m
uniform float u_time_s;
uniform float u_flame_scale;    // the flames' texture size, m (from the fire box)
uniform float u_emission;       // 0 (out) .. 1: the fire's strength, flickering with its heat

in float v_temperature;
in vec3 v_position;

out vec4 o_colour;

#include "noise.glsl"

void main() {
  vec3 p = v_position;
  // How far above the threshold the gas is, over the display range, with a soft start 60 degC
  // below it so that the region's outline is the texture's, not the grid's.
  float heat = (v_temperature - u_fire_temperature_c + 60.0) / max(u_display_max_c - u_fire_temperature_c, 100.0);
  if (heat <= 0.0) discard;
  heat = min(heat, 1.0);
  float half_width = 0.5 * u_tunnel_size.y;
  float edge = smoothstep(0.0, 0.5, half_width - abs(p.y)) * smoothstep(0.0, 0.15, p.z) *
               smoothstep(0.0, 0.4, u_tunnel_size.z - p.z);
  // Tongues: two octaves that rise at different speeds and sway, different for each slice.
  float s = 1.0 / u_flame_scale;
  float sway = 0.35 * sin(1.7 * u_time_s + 0.4 * p.x) + 0.15 * sin(2.9 * u_time_s + 1.3 * p.x);
  vec2 uv = vec2((p.y + sway * p.z * 0.4) * s * 1.6, p.z * s * 0.8 - 1.1 * u_time_s) + vec2(0.37 * p.x, 0.0);
  float n = 0.62 * Noise(uv) + 0.38 * Noise(uv * 2.4 + vec2(5.1, -1.7 * u_time_s));
  // Hotter gas burns over more of the texture; the edge of a tongue is a smooth ramp.
  // Just above the threshold about half the texture burns, from 0.3 of the range above it all.
  float tongue = smoothstep(0.0, 0.3, n - 0.55 + 1.5 * heat);
  float intensity = tongue * (0.55 + 0.45 * heat) * edge * u_emission;
  if (intensity < 0.004) discard;
  // Black-body-like ramp: deep red at the rims, orange, yellow-white in the hottest cores.
  float t = clamp(intensity * (0.6 + 0.6 * n), 0.0, 1.0);
  // Green and blue stay well under red: where several slices add up, red saturates first, and a
  // yellower mix would turn olive once the smoke in front dims it.
  vec3 colour = mix(vec3(0.55, 0.08, 0.01), vec3(1.0, 0.38, 0.05), smoothstep(0.0, 0.5, t));
  colour = mix(colour, vec3(1.0, 0.6, 0.12), smoothstep(0.6, 1.0, t));
  // Each slice stands for its slab: thin slabs glow less, so that the total does not follow the
  // grid; a dozen slabs of a metre or more add up to full brightness.
  float slab = 0.35 * (1.0 - exp(-u_slice_spacing / 1.0)) * u_depth_scale;
  // Premultiplied light, covering half as much as it adds (Blend::kGlow).
  float a = intensity * slab;
  o_colour = vec4(colour * a, 0.5 * a);
}
