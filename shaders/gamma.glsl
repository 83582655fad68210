// Display encoding (gamma 2.2) of a linear colour in 0..1.
#ifndef TS_GAMMA_GLSL
#define TS_GAMMA_GLSL

// pow(c, 1 / 2.2) within 0.2 of 255 levels (a minimax fit over 0..1): three square roots in
// place of the pow, which a CPU rasterizer evaluates per channel as exp2(log2(c) / 2.2) (on
// llvmpipe, 3 ms of a 1280x720 frame when every pixel of the tunnel paid it).
vec3 EncodeGamma(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
  return clamp(0.93708040 * s1 + 0.13638045 * s2 - 0.02325926 * s3 - 0.05096160 * c, 0.0, 1.0);
}

#endif
