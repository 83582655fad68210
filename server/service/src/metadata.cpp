#include "ts/service/metadata.h"

#include <algorithm>
#include <limits>

#include "ts/service/frame_builder.h"

namespace ts::service {

core::Range RecordSpan(const core::Experiment& experiment) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const core::Sensor& s : experiment.sensors) {
    if (s.series.times_s.empty()) continue;
    lo = std::min(lo, s.series.times_s.front());
    hi = std::max(hi, s.series.times_s.back());
  }
  if (lo > hi) return {0, 0};
  return {lo, hi};
}

std::vector<double> KeyframeTimes(const core::Experiment& experiment) {
  std::vector<double> times;
  for (const core::Sensor& s : experiment.sensors) {
    if (FeedsTemperature(s)) times.insert(times.end(), s.series.times_s.begin(), s.series.times_s.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace ts::service
