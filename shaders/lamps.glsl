// The ceiling lamps' layout (TunnelMesh: LampPositions): u_lamp_count lamps evenly spaced along x,
// the same height and y, so that the lamps near a point follow from its x without a search.
#ifndef TS_LAMPS_GLSL
#define TS_LAMPS_GLSL

const int kMaxLamps = 32;

uniform int u_lamp_count;
uniform vec3 u_lamp_positions[kMaxLamps];

float LampSpacing() { return max(u_lamp_positions[1].x - u_lamp_positions[0].x, 1e-3); }

// The lamp nearest x along the tunnel.
int NearestLamp(float x) {
  return clamp(int(floor((x - u_lamp_positions[0].x) / LampSpacing() + 0.5)), 0, u_lamp_count - 1);
}

// Only the few lamps nearest a point light it noticeably (at five bays the inverse-square falloff
// leaves under 1 %): the first of the 2 * kLampReach + 1 to visit.
const int kLampReach = 2;
int FirstNearLamp(float x) {
  return clamp(NearestLamp(x) - kLampReach, 0, max(u_lamp_count - (2 * kLampReach + 1), 0));
}

// Lamp fittings on the ceiling: 2 m x 0.4 m bright panels at each lamp position (1 inside one).
float LampFitting(vec3 p) {
  // Its position from the layout, not the array: an index that varies per fragment is a gather.
  vec3 lamp = vec3(u_lamp_positions[0].x + float(NearestLamp(p.x)) * LampSpacing(), u_lamp_positions[0].yz);
  vec3 d = abs(p - lamp);
  return step(d.x, 1.0) * step(d.y, 0.2);
}

#endif
