// Importing an FDS case: the &DEVC lines of the input file (ID, XYZ, QUANTITY, SPEC_ID) and the
// device time series of CASE_devc.csv (two header rows: units, then IDs).
//
// THERMOCOUPLE and TEMPERATURE devices become thermocouples; VOLUME FRACTION of OXYGEN, CARBON
// DIOXIDE, CARBON MONOXIDE become gas analysers (converted to %, %, ppm); EXTINCTION COEFFICIENT
// and OPTICAL DENSITY become smoke meters; VELOCITY/U-/V-/W-VELOCITY become velocity probes.
// Other devices (VISIBILITY, FED, FIC, ...) are skipped and listed in `notes`.
// FDS's y (which need not be centred) is shifted so that y = 0 is the tunnel's centreline.
// Errors name the file, line and field. Thread-safe (no state).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::import {

struct FdsOptions {
  // The tunnel box; when absent, taken from the union of the &MESH extents of the input file.
  std::optional<core::Tunnel> tunnel;
  // The experiment's name; when absent, derived from CHID (lower-cased, '_' kept).
  std::optional<std::string> name;
  // What FDS cannot say: the scale the case models. "full" (scale_factor absent or 1) or "model"
  // with scale_factor N > 1 (a 1:N model; physics.md "Scale"). Absent: full, with a note.
  std::optional<std::string> scale;
  std::optional<double> scale_factor;
};

struct FdsCase {
  core::Experiment experiment;
  std::vector<std::string> notes;  // what was skipped or assumed, one line each
};

Result<FdsCase> ReadFds(const std::filesystem::path& fds_file, const std::filesystem::path& devc_csv,
                        const FdsOptions& options);

}  // namespace ts::import
