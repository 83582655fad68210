#version 330 core
// The fire source box as a burning pool: a steel pan with a dark lip, its fuel surface burning
// with the fire's glow (bright, turbulent, flickering with time; dark where it does not burn), its
// sides sooted at the top and lit from above by the flames.

#include "gamma.glsl"

uniform float u_time_s;
uniform float u_fire_glow;  // 0 (cold) .. 1 (burning)
uniform vec3 u_box_lo;      // the box, m
uniform vec3 u_box_hi;

in vec3 v_position;
in vec3 v_normal;
flat in int v_surface;

out vec4 o_colour;

#include "noise.glsl"

void main() {
  vec3 p = v_position;
  vec3 size = u_box_hi - u_box_lo;
  float scale = max(min(size.x, size.y), 0.01);  // texture to the pan's size
  vec3 colour;
  if (v_surface == 4) {
    // The lip: the last few per cent of the pan's width are steel.
    vec2 inset = min(p.xy - u_box_lo.xy, u_box_hi.xy - p.xy) / scale;
    float lip = smoothstep(0.03, 0.07, min(inset.x, inset.y));
    vec2 uv = p.xy / scale * 3.0;
    float cells = 0.6 * Noise(uv + vec2(0.0, -1.3 * u_time_s)) + 0.4 * Noise(uv * 2.3 + vec2(1.7 * u_time_s, 0.0));
    // Burning patches and dark crust between them, so that the pool reads as fuel on fire and not
    // as a lit slab; the hottest patches yellow-white.
    float burning = u_fire_glow * smoothstep(0.25, 0.8, cells);
    vec3 fuel = mix(vec3(0.04, 0.025, 0.015), vec3(0.75, 0.16, 0.01), smoothstep(0.0, 0.45, burning));
    fuel = mix(fuel, vec3(1.0, 0.72, 0.3), smoothstep(0.6, 1.0, burning));
    colour = mix(vec3(0.08, 0.075, 0.07), fuel, lip);
  } else {
    float shade = 0.55 + 0.45 * abs(normalize(v_normal).x);
    float up = clamp((p.z - u_box_lo.z) / max(size.z, 1e-3), 0.0, 1.0);
    vec3 steel = mix(vec3(0.13, 0.13, 0.14), vec3(0.035, 0.03, 0.025), up);  // sooted towards the lip
    // The flames' light on the sides: a warm sheen that grows towards the lip, never a lit face.
    colour = steel * shade + vec3(0.32, 0.11, 0.02) * u_fire_glow * shade * up;
  }
  o_colour = vec4(EncodeGamma(colour), 1.0);
}
