// experiment.toml of a bundle: ExperimentInfo from and to TOML (tunnelsight-bundle/1).
//
// Reading applies every rule of FORMAT.md and the reference checker: required keys and their
// types, the name pattern, scale, a positive tunnel box, a fire box inside the tunnel, known
// ventilation kind and direction (and a velocity whose sign agrees), thresholds, ranges with
// min < max, numeric derivation constants. Absent thresholds take their defaults (400 C, 3, 30 m);
// unknown keys are ignored. toml++'s exceptions are caught here; errors read
// "path:line: [table] key: what". Pure, thread-safe.
#pragma once

#include <filesystem>
#include <string>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::import {

inline constexpr std::string_view kBundleFormat = "tunnelsight-bundle/1";

Result<core::ExperimentInfo> ReadExperimentToml(const std::filesystem::path& path);

// The TOML text for `info`, keys in FORMAT.md's order, numbers in shortest round-trip form.
std::string FormatExperimentToml(const core::ExperimentInfo& info);

// Whether `name` fits the experiment name pattern [a-z0-9_-]+.
bool IsValidExperimentName(std::string_view name);

}  // namespace ts::import
