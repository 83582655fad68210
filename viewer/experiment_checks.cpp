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
  if (options.time_s && (*options.time_s < metadata.start_time_s || *options.time_s > metadata.end_time_s)) {
    check.error = "--time " + Plain(*options.time_s) + ": outside " + name + "'s record, " +
                  Plain(metadata.start_time_s) + " to " + Plain(metadata.end_time_s) + " s";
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
