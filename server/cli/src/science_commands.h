// The science commands of `tunnelsight` on one experiment: probe, visibility, dose and sweep, with
// a readable table or, with --json, the machine-readable contract of docs/cli.md. The answers come
// from ts::core's queries, the same ones the server runs.
#pragma once

#include <ostream>
#include <string_view>

#include "arguments.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::cli {

bool IsScienceCommand(std::string_view command);
Status RunScienceCommand(const Arguments& args, const core::Experiment& experiment, std::ostream& out);

}  // namespace ts::cli
