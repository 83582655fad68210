#version 330 core
// Procedural tunnel materials (asphalt with road markings, tiled walls, concrete ceiling with lamp
// fittings) lit by the ceiling lamps and the fire (tunnel_light.glsl): per fragment, or with
// TS_VERTEX_LIGHT the light tunnel.vert computed at the vertices, interpolated.

#include "gamma.glsl"
#include "lamps.glsl"
#ifdef TS_VERTEX_LIGHT
in vec3 v_light;
#else
#include "tunnel_light.glsl"
#endif

uniform vec3 u_tunnel_size;  // length (x), width (y), height (z), m
uniform vec3 u_camera_position;
uniform vec3 u_background;  // what lies beyond the portals, also the far haze

in vec3 v_position;
in vec3 v_normal;
flat in int v_surface;

out vec4 o_colour;

#include "noise.glsl"

vec3 RoadAlbedo(vec3 p) {
  float grain = 0.6 * Noise(p.xy * 4.0) + 0.4 * Noise(p.xy * 0.7);
  vec3 asphalt = vec3(0.11, 0.11, 0.12) * (0.75 + 0.5 * grain);
  float half_width = 0.5 * u_tunnel_size.y;
  // Solid edge lines 0.5 m from the walls; a dashed centre line, 3 m dashes every 12 m.
  float blur = max(fwidth(p.y), 1e-4);
  float edge = 1.0 - smoothstep(0.075 - blur, 0.075 + blur, abs(abs(p.y) - (half_width - 0.5)));
  float centre = (1.0 - smoothstep(0.075 - blur, 0.075 + blur, abs(p.y))) * step(mod(p.x, 12.0), 3.0);
  return mix(asphalt, vec3(0.85, 0.85, 0.78), max(edge, centre));
}

vec3 WallAlbedo(vec3 p) {
  vec3 concrete = vec3(0.42, 0.41, 0.39) * (0.85 + 0.3 * Noise(vec2(p.x, p.z) * 1.5));
  if (p.z < 0.25) return vec3(0.2, 0.2, 0.2);  // kerb band
  if (p.z > 4.0) return concrete;
  // Ceramic tiles of 0.6 m x 0.3 m with 1 cm grout.
  vec2 tile = vec2(p.x / 0.6, (p.z - 0.25) / 0.3);
  vec2 f = fract(tile);
  // Grout lines filtered by the pixel's footprint, fading to their mean where tiles get smaller
  // than a few pixels, so that distant walls do not shimmer.
  vec2 footprint = max(fwidth(tile), vec2(1e-4));
  const vec2 kGrout = vec2(0.017, 0.033);
  vec2 line = 1.0 - smoothstep(kGrout - footprint, kGrout + footprint, f);
  float fade = clamp(2.0 - 4.0 * max(footprint.x, footprint.y), 0.0, 1.0);
  float grout = mix(kGrout.x + kGrout.y, max(line.x, line.y), fade);
  vec3 tile_colour = vec3(0.80, 0.81, 0.76) * (0.93 + 0.07 * mix(0.5, Hash(floor(tile)), fade));
  return mix(tile_colour, vec3(0.3, 0.3, 0.28), grout);
}

vec3 CeilingAlbedo(vec3 p) {
  return vec3(0.36, 0.36, 0.35) * (0.8 + 0.4 * Noise(p.xy * 0.8));
}

void main() {
  vec3 p = v_position;
  // TS_SURFACE, when defined (TunnelMesh's fast path compiles one program per surface), makes the
  // surface a constant, so that only its own material is computed: a CPU rasterizer evaluates
  // both sides of a per-fragment choice.
#ifdef TS_SURFACE
  const int surface = TS_SURFACE;
#else
  int surface = v_surface;
#endif
  vec3 albedo = surface == 0 ? RoadAlbedo(p) : (surface == 1 ? WallAlbedo(p) : CeilingAlbedo(p));

#ifdef TS_VERTEX_LIGHT
  vec3 light = v_light;
#else
  vec3 light = TunnelLight(p, normalize(v_normal));
#endif

  vec3 colour = albedo * light;
  if (surface == 2) colour = mix(colour, vec3(1.0, 0.97, 0.9), LampFitting(p));

  // Far surfaces fade into the haze, so that the tunnel's depth reads at a glance.
  float distance_m = length(p - u_camera_position);
  colour = mix(u_background * 0.35, colour, exp(-distance_m / 350.0));
  o_colour = vec4(EncodeGamma(colour), 1.0);
}
