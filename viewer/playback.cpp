#include "playback.h"

#include <algorithm>
#include <cmath>

namespace ts::viewer {

double StepSpeed(double speed, int steps) {
  constexpr double kMin = 0.1, kMax = 16.0;
  const double sign = speed < 0 ? -1.0 : 1.0;
  double magnitude = std::abs(speed);
  for (; steps > 0; --steps) magnitude *= 2.0;
  for (; steps < 0; ++steps) magnitude /= 2.0;
  return sign * std::clamp(magnitude, kMin, kMax);
}

}  // namespace ts::viewer
