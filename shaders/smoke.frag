#version 330 core
// Colour and opacity of a smoke slice. Below the fire threshold: grey smoke whose opacity follows
// Beer–Lambert over the slab the slice stands for, alpha = 1 - exp(-K * spacing * depth scale),
// darker as it thickens, lit orange by the fire's glow close to the fire. Above the threshold:
// flame colour instead of smoke (no smoke where it burns, Algorithm 1). A marbled, drifting texture
// varies the optical depth around its mean, and slices fade out where they meet the walls, road and
// ceiling (seed section 5.3.6).

uniform float u_fire_temperature_c;
uniform float u_display_max_c;
uniform float u_slice_spacing;  // m: the slab each slice stands for
uniform float u_depth_scale;    // 1, or the moving slice's share of its slab (section 5.3.5)
uniform vec3 u_tunnel_size;     // length (x), width (y), height (z), m
uniform float u_time_s;
uniform vec3 u_fire_position;  // where the flames' light comes from, m
uniform float u_fire_glow;     // 0 (cold) .. 1 (burning)

in float v_temperature;
in float v_extinction;
in vec3 v_position;

out vec4 o_colour;

#include "noise.glsl"

void main() {
  vec3 p = v_position;
  float half_width = 0.5 * u_tunnel_size.y;
  // Soft edges 0.6 m in from the walls and 0.3 m from road and ceiling in a road tunnel; in a model
  // tunnel the same share of its width and height (else the fade covers its whole section).
  float fade_y = min(0.6, 0.15 * u_tunnel_size.y), fade_z = min(0.3, 0.05 * u_tunnel_size.z);
  float edge = smoothstep(0.0, fade_y, half_width - abs(p.y)) * smoothstep(0.0, fade_z, p.z) *
               smoothstep(0.0, fade_z, u_tunnel_size.z - p.z);
  float depth = v_extinction * u_slice_spacing * u_depth_scale;  // optical depth of the slab
  float density = 1.0 - exp(-depth);
  // TS_NO_FLAME (SmokeSlices' fast path, for slices nowhere near the flame threshold) leaves the
  // flame's work out: a CPU rasterizer computes both sides of the mix below.
#ifdef TS_NO_FLAME
  const float burning = 0.0;
#else
  float burning = smoothstep(u_fire_temperature_c - 25.0, u_fire_temperature_c + 25.0, v_temperature);
#endif
  // Clear air, the most of most slices: leave before any texture work (1.3 is the marble's peak).
  if (burning == 0.0 && (1.0 - exp(-1.3 * depth)) * edge < 0.004) discard;

  // Smoke.
  vec2 uv_smoke = p.yz * 0.7 + vec2(0.07 * u_time_s, 0.0);
  float marble = 0.7 + 0.6 * (0.6 * Noise(uv_smoke) + 0.4 * Noise(uv_smoke * 3.1 + 3.0));
  vec3 smoke = mix(vec3(0.62, 0.62, 0.6), vec3(0.2, 0.2, 0.2), density);
  vec3 to_fire = u_fire_position - p;
  smoke += vec3(1.0, 0.45, 0.12) * 0.7 * u_fire_glow / (1.0 + dot(to_fire, to_fire) / 400.0);
  // The marble scales the optical depth, with mean 1, so that on average the slab passes exp(-K d).
  float smoke_alpha = 1.0 - exp(-depth * marble);

#ifdef TS_NO_FLAME
  vec3 colour = smoke;
  float alpha = smoke_alpha * edge;
#else
  // Flame: rises (the texture moves up) and sways sideways (seed section 5.3.3.1).
  float heat = clamp((v_temperature - u_fire_temperature_c) /
                     max(u_display_max_c - u_fire_temperature_c, 1.0), 0.0, 1.0);
  vec2 uv_flame = vec2(p.y * 0.9 + 0.4 * sin(u_time_s * 1.3 + p.x), p.z * 0.6 - 1.5 * u_time_s);
  float flicker = 0.5 * Noise(uv_flame) + 0.5 * Noise(uv_flame * 2.3 + 7.0);
  vec3 flame = mix(vec3(0.85, 0.22, 0.02), vec3(1.0, 0.85, 0.35), clamp(heat + 0.4 * flicker - 0.2, 0.0, 1.0));
  float flame_alpha = clamp((0.5 + 0.4 * heat) * (0.75 + 0.5 * flicker), 0.0, 1.0) * u_depth_scale;

  // Flame instead of smoke above the threshold, over a narrow band (`burning`) so that the
  // boundary does not draw a hard line across the tunnel.
  vec3 colour = mix(smoke, flame, burning);
  float alpha = mix(smoke_alpha, flame_alpha, burning) * edge;
#endif
  if (alpha < 0.004) discard;
  o_colour = vec4(min(colour, vec3(1.0)), alpha);
}
