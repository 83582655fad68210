// The promises every importer makes about an experiment it accepts, checked by the bundle and FDS
// fuzz targets: series well formed (times finite and strictly increasing, one value per time),
// its text valid UTF-8 (it is sent in protobuf strings), the bundle writer and reader agree on it,
// and the store takes it whole and gives it back.
// Test code only; a broken promise aborts (ts::fuzz::Require).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ts/core/experiment.h"

namespace ts::fuzz {

// Checks `experiment`, which importer `who` accepted, as above. Uses files under ScratchDir().
void CheckAcceptedExperiment(const core::Experiment& experiment, std::string_view who);
// Checks that an importer's notes (sent in ImportReply.notes) are valid UTF-8.
void CheckNotes(const std::vector<std::string>& notes, std::string_view who);

}  // namespace ts::fuzz
