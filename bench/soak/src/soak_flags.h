// The soak tool's command line: how many clients, for how long, against which server, what each
// streams and how often it asks, and where the report goes. Pure parsing (one ts::cmdline
// declaration, which Usage() formats too); thread-safe (no state).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "ts/cmdline/parse.h"
#include "ts/status.h"

namespace ts::soak {

struct SoakFlags {
  int clients = 8;
  std::chrono::seconds duration{120};
  std::chrono::seconds sample_every{5};
  // Empty: start tunnelsight-server (server_binary) on a fresh database of the dense sample; only
  // then is the server's memory reported.
  std::string server;              // HOST:PORT
  std::string experiment;          // with --server: what to stream and ask about (default: the dense sample)
  int nx = 100, ny = 16, nz = 16;  // the scene each client streams (temperature and CO, float32)
  double speed = 16;               // the scene's playback speed (looping)
  std::chrono::milliseconds query_every{100};  // per client: one query (probe, visibility, dose in turn)
  std::filesystem::path out;                   // also write the report here (markdown)
  std::filesystem::path server_binary;         // default: the one built beside ts_soak
  std::filesystem::path bundle;                // the sample bundle the dense experiment comes from
  bool help = false;
};

std::string Usage();
// kInvalidArgument, one line naming the flag and the value ("--clients: 'x' is not a number from 1
// to 4096"); `refusal`, when given, says whether it was a usage error or a bad value.
Result<SoakFlags> ParseSoakFlags(std::span<const std::string_view> args, cmdline::Refusal* refusal = nullptr);

}  // namespace ts::soak
