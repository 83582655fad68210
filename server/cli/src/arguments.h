// Command-line parsing for `tunnelsight`: the data source (--db FILE or --server HOST:PORT, exactly
// one), the access token for a server (--token TOKEN, anywhere on the line), a command, its
// positional arguments and its options. Pure (the TUNNELSIGHT_TOKEN variable is main's business);
// errors are usage errors (exit status 2) with a one-line message.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ts/client/tls_options.h"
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
  bool help = false;
};

// Which options a command takes: flags have no value, valued options take the next argument.
struct CommandSpec {
  std::string name;
  std::set<std::string> flags;
  std::set<std::string> valued;
  std::size_t min_positional = 0;
  std::size_t max_positional = 0;
  std::string usage;    // e.g. "import BUNDLE_DIR | import --fds CASE.fds CASE_devc.csv [--tunnel L,W,H]"
  bool remote = false;  // also runs against a server (--server)
};

const std::vector<CommandSpec>& Commands();

// kInvalidArgument with a message fit for "usage error: <message>".
Result<Arguments> ParseArguments(const std::vector<std::string>& argv);

// `text` (spaces around it allowed) as a finite number; else kInvalidArgument "--FLAG: 'text' is
// not a number".
Result<double> NumberArgument(const std::string& flag, std::string_view text);

std::string UsageText();

}  // namespace ts::cli
