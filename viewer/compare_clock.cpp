#include "compare_clock.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ts::viewer {

double CompareClock::ShownTimeB(double t_a) const {
  return std::clamp(TimeB(t_a), start_b_s, std::max(start_b_s, end_b_s));
}

std::string CompareClock::OutsideNote(double t_a) const {
  const double t_b = TimeB(t_a);
  if (t_b < start_b_s) return fmt::format("B's record starts {:.1f} s later", start_b_s - t_b);
  if (t_b > end_b_s) return fmt::format("B's record ended {:.1f} s ago", t_b - end_b_s);
  return "";
}

CompareClock MakeCompareClock(const client::ExperimentMetadata& a, const client::ExperimentMetadata& b,
                              const CompareOptions& options) {
  CompareClock clock;
  clock.ignition_a_s = a.ignition_s;
  clock.ignition_b_s = b.ignition_s;
  clock.time_shift_s = options.time_shift_s;
  clock.start_b_s = b.start_time_s;
  clock.end_b_s = b.end_time_s;
  // A scale factor that is not positive is no scale (the metadata's default is 1).
  const double n_a = a.scale_factor > 0 ? a.scale_factor : 1, n_b = b.scale_factor > 0 ? b.scale_factor : 1;
  clock.time_scale = options.froude ? std::sqrt(n_a / n_b) : 1.0;
  return clock;
}

std::string SinceIgnitionLine(double t_s, double ignition_s) {
  return fmt::format("t since ignition {:.1f} s (t = {:.1f} s)", t_s - ignition_s, t_s);
}

}  // namespace ts::viewer
