// The light on a tunnel surface: the ceiling lamps, each dimmed by the smoke below it (seed section
// 5.3.7), and the fire's warm, flickering light, strongest downstream. tunnel.frag evaluates it per
// fragment (--quality full, or per-pixel lighting); tunnel.vert per vertex of the graded tunnel
// mesh (TS_VERTEX_LIGHT), whose interpolation is the approximation docs/bench/viewer-frame-rate.md
// measures.
#ifndef TS_TUNNEL_LIGHT_GLSL
#define TS_TUNNEL_LIGHT_GLSL

#include "lamps.glsl"

uniform float u_lamp_intensity[kMaxLamps];  // 0 (dark) .. 1 (clear air below the lamp)
uniform vec3 u_fire_position;
uniform float u_fire_glow;       // 0 (cold) .. 1 (burning), times the flicker
uniform vec3 u_fire_downstream;  // unit x direction the smoke goes, or 0 (no ventilation)

vec3 TunnelLight(vec3 p, vec3 n) {
  vec3 light = vec3(0.06);
  int first = FirstNearLamp(p.x);
  for (int i = first; i < min(first + 2 * kLampReach + 1, u_lamp_count); ++i) {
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
  return light;
}

#endif
