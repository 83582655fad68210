// The command line's ranges that only the experiment knows: --time within the record, a
// --section's plane inside the tunnel. Checked once the server's metadata has arrived; each broken
// range is one line naming the flag, the value and the range it must lie in. Pure, thread-safe.
#pragma once

#include <string>

#include "options.h"
#include "ts/client/client.h"

namespace ts::viewer {

struct ExperimentCheck {
  std::string error;   // "" when every range holds; else each broken one, "; " between: one line
  // The options with the broken ones dropped (--time: the record's start); --since-ignition
  // applied (usable.time_s is experiment time, usable.since_ignition false).
  ViewerOptions usable;
};

// The valid range of a cross-section plane on `axis` (0 x along, 1 y across, centred, 2 z up).
struct AxisRange {
  double lo = 0, hi = 0;
};
AxisRange SectionRange(int axis, const client::ExperimentMetadata& metadata);

ExperimentCheck CheckAgainstExperiment(const ViewerOptions& options, const client::ExperimentMetadata& metadata);

}  // namespace ts::viewer
