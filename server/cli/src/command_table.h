// The commands of `tunnelsight`, as data: each one's synopsis, operands, flags and valued options,
// with the help text of each, and whether it also runs against a server. arguments.cpp declares
// them to ts::cmdline; the commands read what was given by name (Arguments::flags, ::options).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ts::cli {

struct OptionSpec {
  std::string name;     // without the dashes: "t", "json"
  std::string metavar;  // empty for a flag
  std::string description;
};

struct OperandSpec {
  std::string name;  // as the help shows it: "NAME"
  std::string description;
};

struct CommandSpec {
  std::string name;
  std::string synopsis;  // after the name, e.g. "NAME [--json]"
  std::string description;
  std::vector<OperandSpec> operands;
  std::size_t required_operands = 0;  // the first ones
  std::vector<OptionSpec> options;
  bool remote = false;       // also runs against a server (--server)
  bool server_only = false;  // runs against a server only (the live experiments' commands)

  // "NAME SYNOPSIS", as a usage error quotes it.
  std::string Usage() const { return name + " " + synopsis; }
};

const std::vector<CommandSpec>& Commands();

}  // namespace ts::cli
