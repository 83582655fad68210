#version 330 core
// A cross-section's colour: the seed's scales (section 5.3.8), the GLSL twin of MapColour in
// viewer/render/src/colour_map.cpp (the render tests compare the two). Written as is, without the
// tunnel's gamma, so that a pixel reads as the scale's own colour.

uniform int u_scale;  // 0 temperature, 1 optical density, 2 gas, 3 visibility (ColourScale)
uniform float u_lo;   // the display range; lo > hi reverses the scale
uniform float u_hi;

in float v_value;

out vec4 o_colour;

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

void main() {
  if (isnan(v_value)) discard;
  float t = u_lo == u_hi ? 0.0 : clamp((v_value - u_lo) / (u_hi - u_lo), 0.0, 1.0);
  vec3 colour;
  if (u_scale == 0) colour = HsvToRgb(240.0 * (1.0 - t));
  else if (u_scale == 1) colour = vec3(1.0 - t);
  else if (u_scale == 2) colour = HsvToRgb(120.0 * (1.0 - t));
  else colour = HsvToRgb(120.0 * t);
  o_colour = vec4(colour, 1.0);
}
