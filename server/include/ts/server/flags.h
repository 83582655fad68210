// The command line of tunnelsight-server:
//   tunnelsight-server --db FILE [--listen HOST:PORT] [--threads N] [--tokens FILE [--require-read-token]]
// ParseFlags is pure parsing; LoadAccessPolicy reads the token file the flags name. Thread-safe.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "ts/auth/access.h"
#include "ts/status.h"

namespace ts::server {

struct Flags {
  std::filesystem::path db_file;
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  std::uint16_t port = 7420;
  int worker_threads = 0;  // 0: one per hardware thread, at least 2
  // --tokens FILE: the access tokens (`TOKEN ROLE` lines, ts/auth/token_table.h); empty: none, so
  // nobody may write.
  std::filesystem::path tokens_file;
  bool require_read_token = false;  // --require-read-token: reading needs a token too
  // --tls-cert FILE --tls-key FILE (both or neither): serve TLS only.
  std::filesystem::path tls_cert_file, tls_key_file;
  bool help = false;
};

// The flags in `args` (argv without the program name); "--flag VALUE" and "--flag=VALUE" both work.
// kInvalidArgument naming the flag for an unknown flag, a missing or malformed value, no --db,
// --require-read-token without --tokens, or only one of --tls-cert and --tls-key. With --help / -h, returns help = true and checks nothing else.
Result<Flags> ParseFlags(std::span<const std::string_view> args);

// The access rules `flags` ask for: the token table read from --tokens (refused, with the reason,
// when others may read it or a line is malformed: see TokenTable::Load) and --require-read-token.
// Without --tokens: no table, reads free, writes refused.
Result<auth::AccessPolicy> LoadAccessPolicy(const Flags& flags);

// The usage text, ending in a newline.
std::string Usage();

}  // namespace ts::server
