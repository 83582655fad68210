// How a tunnelsight program's main reports a refused command line and its help, for programs that
// print them the common way: "PROGRAM: MESSAGE" on stderr, the usage after it only for a usage
// error (a bad value's line already says what the option takes), exit status 2; the help on stdout,
// exit status 0. The one place these functions print; they throw nothing.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "ts/cmdline/parse.h"
#include "ts/status.h"

namespace ts::cmdline {

// Prints the refusal `status` (not OK) of kind `refusal`, then `usage` after a usage error.
// Returns 2, the exit status of a refused command line.
int Refuse(std::string_view program, const Status& status, Refusal refusal, const std::string& usage);

// Parses argv[1..] as `declare` says. nullopt: the options were read. Otherwise the exit status,
// after printing the help (0) or the refusal (2).
std::optional<int> ParseOrExit(std::string_view program, const Declaration& declare, int argc, char** argv);

}  // namespace ts::cmdline
