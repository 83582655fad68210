// The command line of tunnelsight-server:
//   tunnelsight-server --db FILE [--listen HOST:PORT] [--threads N]
// Pure parsing, thread-safe.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "ts/status.h"

namespace ts::server {

struct Flags {
  std::filesystem::path db_file;
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  std::uint16_t port = 7420;
  int worker_threads = 0;  // 0: one per hardware thread, at least 2
  bool help = false;
};

// The flags in `args` (argv without the program name); "--flag VALUE" and "--flag=VALUE" both work.
// kInvalidArgument naming the flag for an unknown flag, a missing or malformed value, or no --db.
// With --help / -h, returns help = true and checks nothing else.
Result<Flags> ParseFlags(std::span<const std::string_view> args);

// The usage text, ending in a newline.
std::string Usage();

}  // namespace ts::server
