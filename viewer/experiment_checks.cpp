#include "experiment_checks.h"

#include <sstream>

namespace ts::viewer {
namespace {

// A number as the user would type it back (6 significant digits, no trailing zeros).
std::string Plain(double v) { return (std::ostringstream() << v).str(); }

}  // namespace

AxisRange SectionRange(int axis, const client::ExperimentMetadata& metadata) {
  const auto& size = metadata.tunnel_size_m;  // length, width, height
  if (axis == 0) return {0.0, size[0]};
  if (axis == 1) return {-0.5 * size[1], 0.5 * size[1]};
  return {0.0, size[2]};
}

ExperimentCheck CheckAgainstExperiment(const ViewerOptions& options, const client::ExperimentMetadata& metadata) {
  ExperimentCheck check{"", options};
  const std::string name = metadata.name;
  // --since-ignition: the usable options hold experiment time (alone: the ignition itself).
  if (options.since_ignition) {
    check.usable.time_s = metadata.ignition_s + options.time_s.value_or(0.0);
    check.usable.since_ignition = false;
  }
  const std::optional<double> time_s = check.usable.time_s;
  if (time_s && (*time_s < metadata.start_time_s || *time_s > metadata.end_time_s)) {
    const std::string asked = options.since_ignition
                                  ? Plain(options.time_s.value_or(0.0)) + " --since-ignition (t = " + Plain(*time_s) +
                                        " s, ignition at " + Plain(metadata.ignition_s) + " s)"
                                  : Plain(*time_s);
    check.error = "--time " + asked + ": outside " + name + "'s record, " + Plain(metadata.start_time_s) + " to " +
                  Plain(metadata.end_time_s) + " s";
    check.usable.time_s.reset();
  }
  if (options.section) {
    const AxisRange range = SectionRange(options.section->axis, metadata);
    if (options.section->position_m < range.lo || options.section->position_m > range.hi) {
      const char axis = static_cast<char>('x' + options.section->axis);
      const std::string what = std::string("--section ") + axis + "=" + Plain(options.section->position_m) +
                               ": outside " + name + "'s tunnel, " + axis + " from " + Plain(range.lo) + " to " +
                               Plain(range.hi) + " m";
      check.error += (check.error.empty() ? "" : "; ") + what;
      check.usable.section.reset();
    }
  }
  return check;
}

}  // namespace ts::viewer
