// ts::cmdline: the one way tunnelsight's programs read their command lines, through CLI11. A program
// declares its options, operands and sub-commands once (names, typed values and their checks, help
// text) in a Declaration; Parse runs it on the arguments and Help formats it. Both own the CLI11 app
// and catch what CLI11 throws: no exception leaves them, errors come back as Status values.
//
// The conventions every program gets: -h/--help; "--name VALUE" and "--name=VALUE"; the last of a
// repeated option wins; values are checked as they are read, in command-line order; and every error
// is one line: "--name: 'TEXT' is not WHAT" for a bad value, "unknown flag 'ARG'", "--name needs a
// value", "--name takes no value", "--name METAVAR is required" (or the program's own wording).
// Thread-safe: no state outside the calls.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "ts/status.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace ts::cmdline {

// Declares a program on `app` (its name, description, options, operands, sub-commands, footer);
// what is parsed goes into variables the declaration captures (values.h adds the typed options).
using Declaration = std::function<void(CLI::App& app)>;

// The two kinds of refused command line. Programs print the usage after a usage error only: a bad
// value's line already says what the option takes.
enum class Refusal {
  kUsage,  // an unknown option or operand, a missing value, option or operand
  kValue,  // a value its option does not take
};

// How a program words what CLI11 refuses, where the defaults do not fit (sub-commands, operands).
struct Wording {
  // An argument nothing in `where` takes; default "unknown flag 'ARG'".
  std::function<std::string(const CLI::App& where, const std::string& arg)> unknown;
  // A required option or operand left out; default "NAME METAVAR is required".
  std::function<std::string(const CLI::App& where, const CLI::Option& missing)> missing;
};

enum class Parsed {
  kOptions,  // parsed and stored
  kHelp,     // -h or --help was given (values before it were still checked)
};

// Parses `args` (argv without the program name) as `declare` says. Errors: kInvalidArgument with
// the one-line message; `refusal`, when given, is set to its kind. A declaration that CLI11 itself
// refuses (a programming error) is kInternal.
Result<Parsed> Parse(const Declaration& declare, std::span<const std::string_view> args,
                     Refusal* refusal = nullptr, const Wording& wording = {});

// The help text of the declared program, or of its sub-command `command`, ending in a newline.
std::string Help(const Declaration& declare, std::string_view command = {});

}  // namespace ts::cmdline
