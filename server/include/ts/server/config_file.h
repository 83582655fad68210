// The server's config file (/etc/tunnelsight/server.toml, `--config FILE`): TOML whose top-level
// keys are the command line's options without their dashes, each with the value the flag takes:
//   db = "/var/lib/tunnelsight/tunnelsight.db"
//   listen = "0.0.0.0:7420"
//   threads = 8
//   require-read-token = true
// A flag given on the command line overrides the file's key (docs/operations.md, "The config file").
// Pure apart from reading the file; thread-safe.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ts/status.h"

namespace ts::server {

// One key of the file as the option it stands for, and where it was written (for errors).
struct ConfigSetting {
  std::string flag;                // "--threads"
  std::vector<std::string> value;  // {"8"}; empty for a flag without a value (true)
  int line = 0;                    // 1-based line of the key in the file
};

// The file's settings in the file's order. Errors (kInvalidArgument, one line "FILE:LINE: KEY: ..."):
// a file that cannot be read or is not TOML (with the parser's line and reason), a table or array,
// a key that names no option (or `config`, `help`), a value of the wrong type (a string where a
// number goes is fine: it is checked by the option). A boolean false is left out (the default).
Result<std::vector<ConfigSetting>> ReadConfigFile(const std::filesystem::path& file);

}  // namespace ts::server
