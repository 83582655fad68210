#include "ts/render/tunnel_grading.h"

#include <algorithm>
#include <cmath>

namespace ts::render {
namespace {

// The largest step finest * 2^k allowed at distance `d` from the camera (at least finest).
double StepAt(double d, const RingGrading& g) {
  double step = g.finest_m;
  while (step * 2 <= g.growth * d) step *= 2;
  return step;
}

// The first multiple of `step` beyond x (x itself may be one, up to rounding).
double NextMultiple(double x, double step) { return (std::floor(x / step + 1e-9) + 1) * step; }

}  // namespace

RingGrading TunnelRingGrading(float width_m, float height_m) {
  const float scale = std::min(width_m, height_m);
  return {.finest_m = scale > 0 ? scale / 8.0f : 1.0f, .growth = 0.1f};
}

std::vector<float> GradedRings(float length_m, float camera_x_m, const RingGrading& grading) {
  std::vector<float> rings;
  if (!(length_m > 0) || !(grading.finest_m > 0) || !(grading.growth > 0)) return rings;
  const double length = length_m;
  const double camera = std::clamp(static_cast<double>(camera_x_m), 0.0, length);
  double x = 0;
  rings.push_back(0.0f);
  while (x < length) {
    // A step is judged by its end nearer the camera: towards the camera that is where it ends.
    double step = StepAt(std::abs(x - camera), grading);
    while (step > grading.finest_m) {
      const double end = NextMultiple(x, step);
      const double nearest = (x < camera && end > camera) ? 0.0 : std::min(std::abs(x - camera), std::abs(end - camera));
      if (step <= std::max(static_cast<double>(grading.finest_m), grading.growth * nearest)) break;
      step /= 2;
    }
    x = std::min(NextMultiple(x, step), length);
    rings.push_back(static_cast<float>(x));
  }
  return rings;
}

}  // namespace ts::render
