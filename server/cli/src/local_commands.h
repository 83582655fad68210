// The local-mode commands of `tunnelsight`, run on a database file: import (bundle or FDS), list,
// info, delete, export. Each writes its result to `out` and returns a Status; the caller turns a
// non-OK Status into a one-line message and exit status 1.
#pragma once

#include <ostream>

#include "arguments.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::cli {

Status RunLocalCommand(const Arguments& args, store::ExperimentStore& store, std::ostream& out);

}  // namespace ts::cli
