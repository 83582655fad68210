// What a live experiment is created from, read from a bundle folder (docs/formats.md): the texts of
// experiment.toml and sensors.csv (checked by the server, as an import would), and the signal names
// from signals.csv's header when the folder has one. readings.csv is not read here (`ingest` and
// `replay` send it). Reads files only; not thread-safe only in that the files may change meanwhile.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::cli {

// kNotFound "DIR/experiment.toml: file not found" (and so for sensors.csv); a bad signals.csv
// header names its line. `name`, when given, replaces the experiment's name (experiment.toml's
// top-level `name`).
Result<client::CreateLiveRequest> LiveRequestFromBundle(const std::filesystem::path& dir,
                                                        const std::optional<std::string>& name, double late_window_s);

// `toml` with its top-level `name = ...` set to `name` (added first when it has none).
std::string RenamedToml(std::string_view toml, std::string_view name);

// The whole file; kNotFound "PATH: file not found", kIoError when it cannot be read.
Result<std::string> ReadText(const std::filesystem::path& path);

}  // namespace ts::cli
