#version 330 core
// A cross-section's colour: the seed's scales (section 5.3.8), the GLSL twin of MapColour in
// viewer/render/src/colour_map.cpp (the render tests compare the two), and the uncertainty
// hatching, the twin of HatchColour in viewer/render/src/hatching.cpp (constants in hatching.h).
// Written as is, without the tunnel's gamma, so that a pixel reads as the scale's own colour.

uniform int u_scale;  // 0 temperature, 1 optical density, 2 gas, 3 visibility (ColourScale)
uniform float u_lo;   // the display range; lo > hi reverses the scale
uniform float u_hi;
uniform float u_threshold;  // the error estimate hatched above, in the field's unit; 0: no hatching
uniform float u_nearest_step;  // m between the nearest-sensor lines; 0: none

in float v_value;
in float v_error;
in float v_nearest;

out vec4 o_colour;

const float kHeavyHatchRatio = 3.0;
const float kStripePeriodPx = 10.0;
const float kStripeWidthPx = 3.0;
const float kStripeShade = 0.3;
const float kHeavyGreyMix = 0.8;
const float kGrey = 0.55;

vec3 HsvToRgb(float hue_deg) {  // S = V = 1
  float h = mod(hue_deg, 360.0) / 60.0;
  float x = 1.0 - abs(mod(h, 2.0) - 1.0);
  if (h < 1.0) return vec3(1.0, x, 0.0);
  if (h < 2.0) return vec3(x, 1.0, 0.0);
  if (h < 3.0) return vec3(0.0, 1.0, x);
  if (h < 4.0) return vec3(0.0, x, 1.0);
  if (h < 5.0) return vec3(x, 0.0, 1.0);
  return vec3(1.0, 0.0, x);
}

vec3 Hatch(vec3 colour) {
  bool unknown = isnan(v_error) || isinf(v_error);
  if (u_threshold <= 0.0 || (!unknown && v_error <= u_threshold)) return colour;
  vec3 base = colour;
  if (unknown || v_error > kHeavyHatchRatio * u_threshold) base = mix(colour, vec3(kGrey), kHeavyGreyMix);
  float d = mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), kStripePeriodPx);
  return d < kStripeWidthPx ? base * kStripeShade : base;
}

void main() {
  if (isnan(v_value)) discard;
  float t = u_lo == u_hi ? 0.0 : clamp((v_value - u_lo) / (u_hi - u_lo), 0.0, 1.0);
  vec3 colour;
  if (u_scale == 0) colour = HsvToRgb(240.0 * (1.0 - t));
  else if (u_scale == 1) colour = vec3(1.0 - t);
  else if (u_scale == 2) colour = HsvToRgb(120.0 * (1.0 - t));
  else colour = HsvToRgb(120.0 * t);
  colour = Hatch(colour);
  // Lines of equal distance to the nearest live sensor, every u_nearest_step metres, about 1.5
  // pixels wide whatever the distance (fwidth): where the field is measured and where guessed.
  if (u_nearest_step > 0.0 && v_nearest >= 0.0) {
    float d = v_nearest / u_nearest_step;
    float line = abs(fract(d + 0.5) - 0.5) / max(fwidth(d), 1e-6);
    colour *= mix(0.2, 1.0, smoothstep(0.5, 1.5, line));
  }
  o_colour = vec4(colour, 1.0);
}
