#version 330 core
// Distance markers (the seed's check of the smoke against the computed visibility): a small
// self-lit plate every metre along each wall at eye height, striped so that each one reads at a
// glance: black and yellow bands, every fifth metre orange and every tenth red and white. They are
// opaque and drawn before the smoke, so the smoke hides them as Beer–Lambert says. The same program
// draws the experiment's sensors as small boxes (surface 10, cyan; 11, the picked one, magenta).

#include "gamma.glsl"

uniform vec3 u_camera_position;
uniform vec3 u_background;  // the far haze, as the tunnel's
uniform float u_length_scale;  // the plates' LengthScale (model tunnels); 0 (unset, sensor boxes): 1

in vec3 v_position;
flat in int v_surface;  // 100 + the marker's metre along the tunnel; 10 or 11 a sensor box

out vec4 o_colour;

void main() {
  int metre = v_surface - 100;
  // Four bands over the plate's 0.4 m height (centred at eye height, 1.7 m).
  float scale = u_length_scale > 0.0 ? u_length_scale : 1.0;
  int band = int(floor((v_position.z / scale - 1.5) / 0.1));
  bool odd = (band & 1) == 1;
  vec3 a = vec3(0.95, 0.8, 0.1), b = vec3(0.05);
  if (metre % 10 == 0) {
    a = vec3(0.9, 0.1, 0.08);
    b = vec3(0.95);
  } else if (metre % 5 == 0) {
    a = vec3(1.0, 0.45, 0.05);
  }
  vec3 colour = odd ? b : a;
  if (v_surface == 10) colour = vec3(0.1, 0.9, 1.0);
  if (v_surface == 11) colour = vec3(1.0, 0.15, 0.9);
  float distance_m = length(v_position - u_camera_position);
  colour = mix(u_background * 0.35, colour, exp(-distance_m / 350.0));
  o_colour = vec4(EncodeGamma(colour), 1.0);
}
