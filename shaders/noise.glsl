// Value noise for the procedural textures (materials, the fire box's embers, smoke marbling,
// particles): Hash is a pseudo-random value in [0, 1) per lattice point, Noise a smooth
// interpolation of it between lattice points.
#ifndef TS_NOISE_GLSL
#define TS_NOISE_GLSL

float Hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }

float Noise(vec2 p) {
  vec2 i = floor(p);
  vec2 f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(Hash(i), Hash(i + vec2(1.0, 0.0)), u.x),
             mix(Hash(i + vec2(0.0, 1.0)), Hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

#endif
