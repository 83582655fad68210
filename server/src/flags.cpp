#include "ts/server/flags.h"

#include <CLI/CLI.hpp>

#include <utility>

#include "ts/cmdline/values.h"
#include "ts/proto/host_port.h"

namespace ts::server {
namespace {

// The numeric limits: flag, its value's name, where it goes, the smallest and largest value, what
// it bounds.
struct Limit {
  const char* flag;
  const char* metavar;
  unsigned Flags::*field;
  unsigned min, max;
  const char* description;
};
constexpr Limit kLimits[] = {
    {"--max-connections", "N", &Flags::max_connections, 1, 1'000'000,
     "connections served at once; beyond: an error reply, then the close\n"
     "(default: (open-files limit - 64) / 2, the soft limit raised to the hard)"},
    {"--message-timeout", "S", &Flags::message_timeout_s, 1, 86'400,
     "a message must arrive whole within S s of its first byte (default 30)"},
    {"--unauthenticated-timeout", "S", &Flags::unauthenticated_timeout_s, 1, 86'400,
     "a connection of role none is closed S s after its hello (default 10)"},
    {"--max-buffered-mib", "N", &Flags::max_buffered_mib, 1, 1'048'576,
     "bytes of unfinished messages, all connections together (default 256)"},
    {"--max-queued-mib", "N", &Flags::max_queued_mib, 1, 1'048'576,
     "bytes of replies clients have not read, all together (default 512)"},
    {"--max-queued-mib-per-connection", "N", &Flags::max_queued_mib_per_connection, 1, 1'048'576,
     "the same, per connection (default 128)"},
    {"--max-string-bytes", "N", &Flags::max_string_bytes, 16, 64u << 20,
     "any string a request carries, e.g. a name or id (default 1024)"},
};

std::string NumberFrom(unsigned min, unsigned max) {
  return "a number from " + std::to_string(min) + " to " + std::to_string(max);
}

// The shared HOST:PORT parser, in the server's own words. It resolves nothing: a name passes here
// and Server::Start refuses what is not a literal IP address.
Status StoreListen(std::string_view text, Flags& flags) {
  auto parsed = proto::ParseHostPort(text);
  if (!parsed.ok()) return cmdline::NotA(text, "HOST:PORT");
  flags.host = std::move(parsed->first);
  flags.port = parsed->second;
  return Status::Ok();
}

void Declare(CLI::App& app, Flags& flags) {
  using cmdline::AddOption;
  app.name("tunnelsight-server");
  app.description("Serves one experiment database to tunnelsight clients (proto/README.md).");
  const auto file = cmdline::Text("a file name");
  AddOption(app, "--db", "FILE", flags.db_file, file, "the experiment database (create it with `tunnelsight import`)")
      ->required();
  AddOption(
      app, "--listen", "HOST:PORT", [&flags](std::string_view text) { return StoreListen(text, flags); },
      "where to accept clients (default 127.0.0.1:7420: this machine only;\n"
      "port 0 picks a free port, printed as \"listening on HOST:PORT\")");
  app.add_flag("--create-db", flags.create_db,
               "make --db a new, empty database when the file is missing or 0 bytes\n"
               "(without it such a file is refused; another program's database always is)");
  AddOption(app, "--threads", "N", flags.worker_threads, cmdline::Whole<int>(NumberFrom(1, 256), 1, 256),
            "threads of each worker pool, requests and streaming (default: one per core)");
  AddOption(app, "--tokens", "FILE", flags.tokens_file, file,
            "access tokens, one `TOKEN ROLE` line each (role read, write or admin);\n"
            "the file must be private (chmod 600). Without it nobody may write");
  app.add_flag("--require-read-token", flags.require_read_token, "reading needs a token too (default: anyone may read)");
  AddOption(app, "--tls-cert", "FILE", flags.tls_cert_file, file,
            "serve TLS only, with this PEM certificate chain (and --tls-key);\n"
            "clients connect with --tls (and --tls-ca FILE for a private CA)");
  AddOption(app, "--tls-key", "FILE", flags.tls_key_file, file,
            "the certificate's PEM private key (keep it private: chmod 600)");
  for (const Limit& l : kLimits) {
    AddOption(app, l.flag, l.metavar, flags.*(l.field), cmdline::Whole<unsigned>(NumberFrom(l.min, l.max), l.min, l.max), l.description)
        ->group("Limits (proto/README.md, \"Timeouts and flow control\"); a refusal names its flag");
  }
  app.footer("Stops cleanly on SIGINT or SIGTERM.");
}

}  // namespace

std::string Usage() {
  Flags unused;
  return cmdline::Help([&unused](CLI::App& app) { Declare(app, unused); });
}

Result<Flags> ParseFlags(std::span<const std::string_view> args, cmdline::Refusal* refusal) {
  Flags flags;
  auto parsed = cmdline::Parse([&flags](CLI::App& app) { Declare(app, flags); }, args, refusal);
  if (!parsed.ok()) return parsed.status();
  if (*parsed == cmdline::Parsed::kHelp) {
    flags.help = true;
    return flags;
  }
  // Options that go together: usage errors.
  auto usage = [refusal](std::string message) {
    if (refusal) *refusal = cmdline::Refusal::kUsage;
    return Status::InvalidArgument(std::move(message));
  };
  if (flags.tls_cert_file.empty() != flags.tls_key_file.empty()) return usage("--tls-cert and --tls-key go together");
  if (flags.require_read_token && flags.tokens_file.empty()) {
    return usage("--require-read-token needs --tokens FILE (else nobody could read)");
  }
  return flags;
}

Result<auth::AccessPolicy> LoadAccessPolicy(const Flags& flags) {
  auth::AccessPolicy policy;
  policy.require_read_token = flags.require_read_token;
  if (!flags.tokens_file.empty()) {
    auto table = auth::TokenTable::Load(flags.tokens_file);
    if (!table.ok()) return Status(table.status().code(), "--tokens: " + table.status().message());
    policy.tokens = std::move(table).value();
  }
  return policy;
}

}  // namespace ts::server
