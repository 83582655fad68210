// The pieces of docs/cli.md's --json contract that several printers share, as nlohmann-json values
// for JsonText (json_text.h). Pure functions.
#pragma once

#include <optional>

#include "ts/core/experiment.h"
#include "ts/json.h"
#include "ts/store/experiment_store.h"

namespace ts::cli {

// [x, y, z].
Json PointJson(const core::Vec3& p);
// The number, or null when there is none (a level never reached, a fan that did not run).
Json OrNull(const std::optional<double>& v);
// An experiment as `list --json` and `import --json` give it: {"name", "title", "scale",
// "sensor_count", "start_time_s", "end_time_s", "imported_at_unix_s"}.
Json SummaryJson(const store::ExperimentSummary& e);

}  // namespace ts::cli
