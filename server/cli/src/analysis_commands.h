// The analysis commands of `tunnelsight` (docs/cli.md, "Analysis"): history, line, front and
// compare, asked through the client library in both modes (so local and remote answers are the
// same bytes), and --since-ignition, which every time option of the science commands accepts.
// Errors are user errors (exit status 1) naming the option or, from the server, the field.
#pragma once

#include <ostream>
#include <string_view>

#include "arguments.h"
#include "client_source.h"

namespace ts::cli {

bool IsAnalysisCommand(std::string_view command);
Status RunAnalysisCommand(const Arguments& args, ClientSource& source, std::ostream& out);

// With --since-ignition, `args` with the command's time options (--t, --from, --to, --start) moved
// from time since the experiment's ignition to experiment time; `args` unchanged without it.
Result<Arguments> ResolveSinceIgnition(const Arguments& args, ClientSource& source);

}  // namespace ts::cli
