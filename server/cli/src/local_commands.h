// The commands that change or copy a database file, local mode only: import (bundle or FDS),
// delete, export. Each writes its result to `out` and returns a Status; the caller turns a non-OK
// Status into a one-line message and exit status 1. The reading commands are read_commands.h.
#pragma once

#include <ostream>
#include <string_view>

#include "arguments.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::cli {

bool IsStoreCommand(std::string_view command);
// REQUIRES: IsStoreCommand(args.command) and args.db.
Status RunStoreCommand(const Arguments& args, store::ExperimentStore& store, std::ostream& out);

}  // namespace ts::cli
