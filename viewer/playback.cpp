#include "playback.h"

#include <algorithm>
#include <cmath>

namespace ts::viewer {

std::optional<KeyframePair> Bracket(std::span<const double> times_s, double t_s) {
  if (times_s.empty()) return std::nullopt;
  if (t_s <= times_s.front()) return KeyframePair{0, 0, 0.0f};
  const std::size_t last = times_s.size() - 1;
  if (t_s >= times_s.back()) return KeyframePair{last, last, 0.0f};
  // The first keyframe after t: t lies in [times[after-1], times[after]).
  const auto after = static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), t_s) - times_s.begin());
  const std::size_t before = after - 1;
  return KeyframePair{before, after, MixBetween(times_s[before], times_s[after], t_s)};
}

float MixBetween(double t0_s, double t1_s, double t_s) {
  if (t1_s <= t0_s) return 0.0f;
  return static_cast<float>(std::clamp((t_s - t0_s) / (t1_s - t0_s), 0.0, 1.0));
}

double StepSpeed(double speed, int steps) {
  constexpr double kMin = 0.1, kMax = 16.0;
  const double sign = speed < 0 ? -1.0 : 1.0;
  double magnitude = std::abs(speed);
  for (; steps > 0; --steps) magnitude *= 2.0;
  for (; steps < 0; ++steps) magnitude /= 2.0;
  return sign * std::clamp(magnitude, kMin, kMax);
}

}  // namespace ts::viewer
