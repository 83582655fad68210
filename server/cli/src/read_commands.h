// The commands that only read, in either mode: list, info, probe, visibility, dose, sweep and
// series. Each reads its question from the arguments, asks the data source and prints the answer
// (catalog_output.h, science_output.h); the source decides whether it is computed here (--db) or by
// a server (--server), and nothing else differs.
#pragma once

#include <ostream>
#include <string_view>

#include "arguments.h"
#include "data_source.h"
#include "ts/status.h"

namespace ts::cli {

bool IsReadCommand(std::string_view command);
// REQUIRES: IsReadCommand(args.command).
Status RunReadCommand(const Arguments& args, DataSource& source, std::ostream& out);

}  // namespace ts::cli
