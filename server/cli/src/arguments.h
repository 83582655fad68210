// Command-line parsing for `tunnelsight`: the data source (--db FILE or --server HOST:PORT, exactly
// one), the access token for a server (--token TOKEN, anywhere on the line), a command, its
// operands and its options, declared once with ts::cmdline (UsageText formats the same
// declaration). Pure (the TUNNELSIGHT_TOKEN variable is main's business); errors are usage errors
// (exit status 2) with a one-line message. The command options' values are read by the commands
// (questions.h), whose errors are user errors (exit status 1).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "ts/client/tls_options.h"
#include "ts/cmdline/parse.h"
#include "ts/status.h"

namespace ts::cli {

struct ServerAddress {
  std::string host;
  std::uint16_t port = 0;
  std::string text;  // as given, "HOST:PORT"
};

struct Arguments {
  std::optional<std::string> db;               // --db FILE (local mode)
  std::optional<ServerAddress> server;         // --server HOST:PORT (remote mode)
  std::optional<std::string> token;            // --token TOKEN (remote mode only)
  client::TlsOptions tls;                      // --tls [--tls-ca FILE] (remote mode only)
  std::string command;                         // import, list, info, delete, export, probe, ...
  std::vector<std::string> positional;         // the command's operands
  std::set<std::string> flags;                 // e.g. "json", "fds"
  std::map<std::string, std::string> options;  // e.g. "tunnel" -> "10,0.4,0.3"
  bool help = false;                           // -h/--help: for `command` when one was given
};

// kInvalidArgument with a message fit for "usage error: <message>"; `refusal`, when given, says
// whether the usage should follow it (not after a bad value, such as a --server that is not
// HOST:PORT).
Result<Arguments> ParseArguments(const std::vector<std::string>& argv, cmdline::Refusal* refusal = nullptr);

// `text` (spaces around it allowed) as a finite number; else kInvalidArgument "--FLAG: 'text' is
// not a number".
Result<double> NumberArgument(const std::string& flag, std::string_view text);

// The help of the whole tool, or of one of its commands.
std::string UsageText(std::string_view command = {});

}  // namespace ts::cli
