// The command line of tunnelsight-server:
//   tunnelsight-server [--config FILE] --db FILE [--listen HOST:PORT] [--threads N] [--tokens FILE
//   [--require-read-token]]
//                      [limits: --max-connections N --message-timeout S ... (Usage())]
// ParseFlags is pure parsing (one ts::cmdline declaration, which Usage() formats too);
// LoadAccessPolicy reads the token file the flags name. Thread-safe.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "ts/auth/access.h"
#include "ts/cmdline/parse.h"
#include "ts/server/limits.h"
#include "ts/status.h"

namespace ts::server {

struct Flags {
  // --config FILE: settings read first (ts/server/config_file.h); the command line overrides them.
  std::filesystem::path config_file;
  std::filesystem::path db_file;
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  std::uint16_t port = 7420;
  int worker_threads = 0;  // 0: one per hardware thread, at least 2
  // --tokens FILE: the access tokens (`TOKEN ROLE` lines, ts/auth/token_table.h); empty: none, so
  // nobody may write.
  std::filesystem::path tokens_file;
  bool require_read_token = false;  // --require-read-token: reading needs a token too
  bool create_db = false;  // --create-db: make --db a new database when missing or empty (docs/store.md)
  // --tls-cert FILE --tls-key FILE (both or neither): serve TLS only.
  std::filesystem::path tls_cert_file, tls_key_file;
  // Limits (proto/README.md "Timeouts and flow control"; net::SessionOptions says what each does).
  unsigned max_connections = 0;             // --max-connections N; 0: (open-files limit - 64) / descriptors each
  unsigned message_timeout_s = 30;          // --message-timeout S: a message arrives whole within S s of its first byte
  unsigned unauthenticated_timeout_s = 10;  // --unauthenticated-timeout S: role none is closed S s after its hello
  unsigned max_buffered_mib = kDefaultMaxBufferedMib;  // --max-buffered-mib N: unfinished messages, server-wide
  unsigned max_queued_mib = kDefaultMaxQueuedMib;      // --max-queued-mib N: replies clients have not read, server-wide
  unsigned max_queued_mib_per_connection = 128;  // --max-queued-mib-per-connection N
  unsigned max_string_bytes = 1024;         // --max-string-bytes N: any string of a request
  // --http HOST:PORT: the web page and WebSocket clients (docs/web.md); off when http_port is unset.
  std::string http_host;
  std::optional<std::uint16_t> http_port;
  // --web-root DIR: the page's files served on --http (default: the install's share/tunnelsight/web).
  std::filesystem::path web_root;
  // --metrics HOST:PORT: Prometheus text at GET /metrics (docs/operations.md); off when unset.
  std::string metrics_host;
  std::optional<std::uint16_t> metrics_port;
  bool help = false;
};

// The flags in `args` (argv without the program name); "--flag VALUE" and "--flag=VALUE" both work.
// kInvalidArgument, one line naming the flag, for an unknown flag, a missing or malformed value
// ("--threads: 'x' is not a number from 1 to 256"), no --db, --require-read-token without
// --tokens, or only one of --tls-cert and --tls-key; `refusal`, when given, says whether that was a
// usage error or a bad value. With --help / -h, returns help = true and checks nothing else (but
// the values given before it). With --config FILE the file's settings are applied first (refused,
// naming FILE:LINE: KEY, as ts/server/config_file.h says) and the command line's flags then
// override them; --db is required from one of the two.
Result<Flags> ParseFlags(std::span<const std::string_view> args, cmdline::Refusal* refusal = nullptr);

// The access rules `flags` ask for: the token table read from --tokens (refused, with the reason,
// when others may read it or a line is malformed: see TokenTable::Load) and --require-read-token.
// Without --tokens: no table, reads free, writes refused.
Result<auth::AccessPolicy> LoadAccessPolicy(const Flags& flags);

// The usage text, ending in a newline.
std::string Usage();

}  // namespace ts::server
