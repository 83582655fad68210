// Value noise for the procedural textures (materials, the fire box's embers, smoke marbling,
// particles): Hash is a pseudo-random value in [0, 1) per lattice point, Noise a smooth
// interpolation of it between lattice points.
#ifndef TS_NOISE_GLSL
#define TS_NOISE_GLSL

// Integer multiplies and an xor (iq's "integer hash III"), no sin(): a CPU rasterizer (llvmpipe)
// evaluates sin() as a long polynomial with range reduction, four times per Noise(), and the road,
// walls, smoke and flames call Noise() for nearly every pixel. Callers pass lattice points.
float Hash(vec2 p) {
  uvec2 q = uvec2(ivec2(floor(p))) * uvec2(1597334673u, 3812015801u);
  uint n = (q.x ^ q.y) * 1597334673u;
  return float(n) * (1.0 / 4294967296.0);
}

float Noise(vec2 p) {
  vec2 i = floor(p);
  vec2 f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(Hash(i), Hash(i + vec2(1.0, 0.0)), u.x),
             mix(Hash(i + vec2(0.0, 1.0)), Hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

#endif
