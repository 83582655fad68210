#version 330 core
// Procedural tunnel materials (asphalt with road markings, tiled walls, concrete ceiling with lamp
// fittings) lit by ceiling lamps at even spacing, each dimmed by the smoke below it (seed section
// 5.3.7), and by the fire's warm, flickering light, strongest downstream.

const int kMaxLamps = 32;

uniform vec3 u_tunnel_size;  // length (x), width (y), height (z), m
uniform int u_lamp_count;
uniform vec3 u_lamp_positions[kMaxLamps];
uniform float u_lamp_intensity[kMaxLamps];  // 0 (dark) .. 1 (clear air below the lamp)
uniform vec3 u_fire_position;
uniform float u_fire_glow;       // 0 (cold) .. 1 (burning), times the flicker
uniform vec3 u_fire_downstream;  // unit x direction the smoke goes, or 0 (no ventilation)
uniform vec3 u_camera_position;
uniform vec3 u_background;  // what lies beyond the portals, also the far haze

in vec3 v_position;
in vec3 v_normal;
flat in int v_surface;

out vec4 o_colour;

float Hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }

float Noise(vec2 p) {
  vec2 i = floor(p);
  vec2 f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(Hash(i), Hash(i + vec2(1.0, 0.0)), u.x),
             mix(Hash(i + vec2(0.0, 1.0)), Hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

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

// Lamps are evenly spaced along x, so only the few nearest a point light it noticeably (at five
// bays the inverse-square falloff leaves under 1 %): the first of the 2 * kReach + 1 to visit.
const int kReach = 2;
int FirstNearLamp(float x) {
  float spacing = max(u_lamp_positions[1].x - u_lamp_positions[0].x, 1e-3);
  int nearest = int(floor(x / spacing));
  return clamp(nearest - kReach, 0, max(u_lamp_count - (2 * kReach + 1), 0));
}

// Lamp fittings on the ceiling: 2 m x 0.4 m bright panels at each lamp position.
float LampFitting(vec3 p, int first) {
  float lit = 0.0;
  for (int i = first; i < min(first + 2 * kReach + 1, u_lamp_count); ++i) {
    vec3 d = abs(p - u_lamp_positions[i]);
    lit = max(lit, step(d.x, 1.0) * step(d.y, 0.2));
  }
  return lit;
}

void main() {
  vec3 p = v_position;
  vec3 n = normalize(v_normal);
  // TS_SURFACE, when defined (TunnelMesh's fast path compiles one program per surface), makes the
  // surface a constant, so that only its own material is computed: a CPU rasterizer evaluates
  // both sides of a per-fragment choice.
#ifdef TS_SURFACE
  const int surface = TS_SURFACE;
#else
  int surface = v_surface;
#endif
  vec3 albedo = surface == 0 ? RoadAlbedo(p) : (surface == 1 ? WallAlbedo(p) : CeilingAlbedo(p));

  vec3 light = vec3(0.06);
  int first = FirstNearLamp(p.x);
  for (int i = first; i < min(first + 2 * kReach + 1, u_lamp_count); ++i) {
    vec3 to_lamp = u_lamp_positions[i] - p;
    float d2 = dot(to_lamp, to_lamp);
    float lambert = max(dot(n, to_lamp * inversesqrt(max(d2, 1e-4))), 0.0);
    light += vec3(1.0, 0.95, 0.85) * 2.2 * u_lamp_intensity[i] * lambert / (1.0 + 0.02 * d2);
  }
  vec3 to_fire = u_fire_position - p;
  float f2 = dot(to_fire, to_fire);
  float fire_lambert = max(dot(n, to_fire * inversesqrt(max(f2, 1e-4))), 0.0);
  // Directed downstream: full strength there, a third of it upstream; even all round without flow.
  float along = dot(-to_fire * inversesqrt(max(f2, 1e-4)), u_fire_downstream);
  float lobe = dot(u_fire_downstream, u_fire_downstream) > 0.5 ? mix(0.33, 1.0, 0.5 + 0.5 * along) : 0.8;
  light += vec3(1.0, 0.5, 0.15) * 6.0 * u_fire_glow * lobe * fire_lambert / (1.0 + 0.004 * f2);

  vec3 colour = albedo * light;
  if (surface == 2) colour = mix(colour, vec3(1.0, 0.97, 0.9), LampFitting(p, first));

  // Far surfaces fade into the haze, so that the tunnel's depth reads at a glance.
  float distance_m = length(p - u_camera_position);
  colour = mix(u_background * 0.35, colour, exp(-distance_m / 350.0));
  o_colour = vec4(pow(clamp(colour, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
