// Over the burning fuel the gas is flame, not smoke: within the fire box's footprint (x and y,
// faded over a quarter of the box's width around it) the gas counts as burning from 40 % of the
// fire threshold's rise above ambient instead of from the threshold itself. The server's smoke
// there is the default correlation's (extinction from the temperature rise), which would hide
// the flames behind the hot gas at the fire's upstream edge; the seed's Algorithm 1 draws no smoke
// where it burns. smoke_slices.cpp's BurningTemperatureC is the same on the CPU (which slices
// and triangles can burn); keep the two alike.
#ifndef TS_BURNING_GLSL
#define TS_BURNING_GLSL

uniform vec3 u_fire_box_lo;  // the fire box, m
uniform vec3 u_fire_box_hi;
uniform float u_ambient_c;

const float kFuelRiseFactor = 2.5;  // 1 / 0.4

float BurningTemperature(vec3 p, float t) {
  vec2 size = u_fire_box_hi.xy - u_fire_box_lo.xy;
  float margin = max(0.25 * min(size.x, size.y), 1e-3);
  vec2 inside = min(p.xy - u_fire_box_lo.xy, u_fire_box_hi.xy - p.xy);  // > 0 within the footprint
  float over_fuel = smoothstep(-margin, 0.0, min(inside.x, inside.y));
  return u_ambient_c + max(t - u_ambient_c, 0.0) * mix(1.0, kFuelRiseFactor, over_fuel) + min(t - u_ambient_c, 0.0);
}

#endif
