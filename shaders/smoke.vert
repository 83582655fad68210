#version 330 core
// Smoke slices (seed section 5.3.2, Algorithm 1): each vertex carries the temperature and the
// extinction coefficient of the two keyframes around the playback time; they are interpolated
// here, every frame, by u_mix. u_offset_x moves a whole slice along the tunnel (the moving slice
// in front of the camera, section 5.3.5). The light the smoke scatters is computed here, per
// vertex (a slice's vertices are a few metres apart, the light varies over tens): the nearest
// ceiling lamps, each dimmed by the smoke below it (section 5.3.7), and the fire's flickering
// light, which reaches only a few metres into smoke (u_fire_reach) so that it tints only the smoke
// near the fire.

#include "lamps.glsl"
#ifndef TS_NO_FLAME
#include "burning.glsl"
#endif

uniform mat4 u_view_projection;
uniform float u_mix;       // 0: the earlier keyframe, 1: the later one
uniform float u_offset_x;  // m along x; 0 for a slice in its own place
uniform float u_lamp_intensity[kMaxLamps];  // 0 (dark) .. 1 (clear air below the lamp)
uniform vec3 u_fire_position;
uniform float u_fire_light;  // 0 (cold) .. 1 (burning), times the flicker
uniform float u_fire_reach;  // m: the fire's light on the smoke falls to half this far away

in vec3 a_position;
in float a_temp0;  // degC at the earlier keyframe
in float a_temp1;  // degC at the later keyframe
in float a_ext0;   // extinction coefficient K, 1/m, at the earlier keyframe
in float a_ext1;   // ... at the later one

out float v_temperature;  // degC, as burning counts it (burning.glsl)
out float v_extinction;
out vec3 v_position;
out float v_lamp_light;  // the lamps' light here, 0 .. 1.2
out float v_fire_light;  // the fire's light here, 0 .. 1

void main() {
  v_extinction = max(mix(a_ext0, a_ext1, u_mix), 0.0);
  vec3 p = a_position + vec3(u_offset_x, 0.0, 0.0);
#ifdef TS_NO_FLAME
  v_temperature = 0.0;  // not read
#else
  v_temperature = BurningTemperature(p, mix(a_temp0, a_temp1, u_mix));
#endif
  v_position = p;
  // Lamps: an inverse-square falloff over half a lamp spacing, so that between two lamps the
  // smoke is about as lit as under one.
  float reach2 = 0.25 * LampSpacing() * LampSpacing();
  float lamps = 0.0;
  int first = FirstNearLamp(p.x);
  for (int i = first; i < min(first + 2 * kLampReach + 1, u_lamp_count); ++i) {
    vec3 d = u_lamp_positions[i] - p;
    lamps += u_lamp_intensity[i] / (1.0 + dot(d, d) / reach2);
  }
  vec3 to_fire = u_fire_position - p;
  float fire = u_fire_light / (1.0 + dot(to_fire, to_fire) / (u_fire_reach * u_fire_reach));
  v_lamp_light = min(lamps, 1.2);
  v_fire_light = fire;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
