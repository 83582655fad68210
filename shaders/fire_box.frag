#version 330 core
// The fire source box: a dark steel pan whose top burns with the fire's glow (flickering with
// time) and whose sides catch its light.

#include "gamma.glsl"

uniform float u_time_s;
uniform float u_fire_glow;  // 0 (cold) .. 1 (burning)

in vec3 v_position;
in vec3 v_normal;
flat in int v_surface;

out vec4 o_colour;

#include "noise.glsl"

void main() {
  vec3 colour;
  if (v_surface == 4) {
    float flicker = Noise(v_position.xy * 1.5 + vec2(0.0, -2.0 * u_time_s));
    vec3 embers = mix(vec3(0.35, 0.05, 0.0), vec3(1.0, 0.75, 0.25), flicker);
    colour = mix(vec3(0.12, 0.11, 0.1), embers, u_fire_glow);
  } else {
    float shade = 0.55 + 0.45 * abs(normalize(v_normal).x);
    colour = vec3(0.22, 0.22, 0.24) * shade + vec3(0.6, 0.25, 0.05) * u_fire_glow * shade;
  }
  o_colour = vec4(EncodeGamma(colour), 1.0);
}
