#include "ts/service/metadata.h"

#include <algorithm>
#include <limits>

#include "ts/service/frame_builder.h"

namespace ts::service {

std::vector<double> KeyframeTimes(const core::Experiment& experiment) {
  std::vector<double> times;
  // Sensors logged together share their times: each distinct column is merged once (a live record
  // of 2,000 channels has one), not once per sensor.
  const std::vector<double>* last = nullptr;
  for (const core::Sensor& s : experiment.sensors) {
    if (!FeedsTemperature(s)) continue;
    if (last != nullptr && *last == s.series.times_s) continue;
    last = &s.series.times_s;
    times.insert(times.end(), s.series.times_s.begin(), s.series.times_s.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace ts::service
