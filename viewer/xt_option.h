// The analysis panels' command line values (issue 18): --front FIELD:LEVEL[,Z], the smoke front's
// x–t panel of FIELD crossing LEVEL (in the field's unit) along a line at height Z (default: the
// server's, 0.9 of the tunnel's height; eye height for visibility and fed). Pure; thread-safe.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::viewer {

struct FrontOption {
  std::string field = "temperature";
  double level = 50;
  std::optional<double> z_m;
};

// "FIELD:LEVEL[,Z]", FIELD a cross-section field (options.h SectionFieldNames) or "fed", LEVEL and
// Z finite numbers; else ts::cmdline's "'TEXT' is not WHAT".
Result<FrontOption> ParseFrontOption(std::string_view text);

// The front request of `front` over the whole record at the experiment's keyframe times, the
// server's default line (the centreline) and spacing.
client::FrontRequest FrontRequestOf(const std::string& experiment, const FrontOption& front);

// The history request of every HistoryFieldNames() field at `point_m` over the whole record.
client::HistoryRequest HistoryRequestAt(const std::string& experiment, const std::array<double, 3>& point_m);

// The fields a point's history offers, in the chooser's order (temperature first: the default).
const std::vector<std::string>& HistoryFieldNames();

}  // namespace ts::viewer
