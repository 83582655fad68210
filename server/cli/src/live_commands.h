// The commands that record a live experiment on a server (docs/cli.md, "Live experiments"):
// `live-create BUNDLE_DIR` (experiment.toml, sensors.csv, the signal names of signals.csv),
// `ingest NAME --follow readings.csv [--signals signals.csv]` (tails files a logger writes, resumes
// from what the server acknowledged), `replay BUNDLE_DIR --speed N` (a stored bundle played as if
// live) and `live-close NAME`. All need --server and a token of role write. Progress goes to `out`,
// the retries while the server is unreachable to `err`. Not thread-safe.
#pragma once

#include <ostream>
#include <string_view>

#include "arguments.h"
#include "client_source.h"
#include "ts/status.h"

namespace ts::cli {

bool IsLiveCommand(std::string_view command);
// REQUIRES: IsLiveCommand(args.command) and a Remote `source`.
Status RunLiveCommand(const Arguments& args, ClientSource& source, std::ostream& out, std::ostream& err);

}  // namespace ts::cli
