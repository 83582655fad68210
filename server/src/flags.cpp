#include "ts/server/flags.h"

#include <charconv>
#include <optional>
#include <utility>

#include "ts/proto/host_port.h"

namespace ts::server {
namespace {

std::optional<unsigned> ParseUnsigned(std::string_view text) {
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The shared HOST:PORT parser, in the server's own words. It resolves nothing: a name passes here
// and Server::Start refuses what is not a literal IP address.
Status ParseListen(std::string_view text, Flags& flags) {
  auto parsed = proto::ParseHostPort(text);
  if (!parsed.ok()) return Status::InvalidArgument("--listen: '" + std::string(text) + "' is not HOST:PORT");
  flags.host = std::move(parsed->first);
  flags.port = parsed->second;
  return Status::Ok();
}

}  // namespace

std::string Usage() {
  return "usage: tunnelsight-server --db FILE [--listen HOST:PORT] [--threads N] [--tokens FILE "
         "[--require-read-token]] [--tls-cert FILE --tls-key FILE]\n"
         "  --db FILE             the experiment database (create it with `tunnelsight import`)\n"
         "  --listen HOST:PORT    where to accept clients (default 127.0.0.1:7420: this machine only;\n"
         "                        port 0 picks a free port, printed as \"listening on HOST:PORT\")\n"
         "  --create-db           make --db a new, empty database when the file is missing or 0 bytes\n"
         "                        (without it such a file is refused; another program's database always is)\n"
         "  --threads N           threads of each worker pool, requests and streaming (default: one per core)\n"
         "  --tokens FILE         access tokens, one `TOKEN ROLE` line each (role read, write or admin);\n"
         "                        the file must be private (chmod 600). Without it nobody may write\n"
         "  --require-read-token  reading needs a token too (default: anyone may read)\n"
         "  --tls-cert FILE       serve TLS only, with this PEM certificate chain (and --tls-key);\n"
         "                        clients connect with --tls (and --tls-ca FILE for a private CA)\n"
         "  --tls-key FILE        the certificate's PEM private key (keep it private: chmod 600)\n"
         "Limits (proto/README.md, \"Timeouts and flow control\"); a refusal names its flag:\n"
         "  --max-connections N   connections served at once; beyond: an error reply, then the close\n"
         "                        (default: (open-files limit - 64) / 2, the soft limit raised to the hard)\n"
         "  --message-timeout S   a message must arrive whole within S s of its first byte (default 30)\n"
         "  --unauthenticated-timeout S  a connection of role none is closed S s after its hello (default 10)\n"
         "  --max-buffered-mib N  bytes of unfinished messages, all connections together (default 256)\n"
         "  --max-queued-mib N    bytes of replies clients have not read, all together (default 512)\n"
         "  --max-queued-mib-per-connection N  the same, per connection (default 128)\n"
         "  --max-string-bytes N  any string a request carries, e.g. a name or id (default 1024)\n"
         "  -h, --help            this text\n"
         "Stops cleanly on SIGINT or SIGTERM.\n";
}

Result<Flags> ParseFlags(std::span<const std::string_view> args) {
  Flags flags;
  bool have_db = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (arg == "-h" || arg == "--help") {
      flags.help = true;
      return flags;
    }
    std::string_view name = arg;
    std::optional<std::string_view> value;
    if (const auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    }
    if (name == "--create-db") {
      if (value) return Status::InvalidArgument("--create-db takes no value");
      flags.create_db = true;
      continue;
    }
    if (name == "--require-read-token") {
      if (value) return Status::InvalidArgument("--require-read-token takes no value");
      flags.require_read_token = true;
      continue;
    }
    // The numeric limits: flag, where it goes, the smallest and largest value.
    struct Limit {
      std::string_view flag;
      unsigned Flags::*field;
      unsigned min, max;
    };
    static constexpr Limit kLimits[] = {
        {"--max-connections", &Flags::max_connections, 1, 1'000'000},
        {"--message-timeout", &Flags::message_timeout_s, 1, 86'400},
        {"--unauthenticated-timeout", &Flags::unauthenticated_timeout_s, 1, 86'400},
        {"--max-buffered-mib", &Flags::max_buffered_mib, 1, 1'048'576},
        {"--max-queued-mib", &Flags::max_queued_mib, 1, 1'048'576},
        {"--max-queued-mib-per-connection", &Flags::max_queued_mib_per_connection, 1, 1'048'576},
        {"--max-string-bytes", &Flags::max_string_bytes, 16, 64u << 20},
    };
    const Limit* limit = nullptr;
    for (const Limit& l : kLimits) {
      if (name == l.flag) limit = &l;
    }
    if (name != "--db" && name != "--listen" && name != "--threads" && name != "--tokens" && name != "--tls-cert" &&
        name != "--tls-key" && !limit) {
      return Status::InvalidArgument("unknown flag '" + std::string(arg) + "'");
    }
    if (!value) {
      if (i + 1 >= args.size()) return Status::InvalidArgument(std::string(name) + " needs a value");
      value = args[++i];
    }
    if (limit) {
      const auto n = ParseUnsigned(*value);
      if (!n || *n < limit->min || *n > limit->max) {
        return Status::InvalidArgument(std::string(name) + ": '" + std::string(*value) + "' is not a number from " +
                                       std::to_string(limit->min) + " to " + std::to_string(limit->max));
      }
      flags.*(limit->field) = *n;
    } else if (name == "--db") {
      if (value->empty()) return Status::InvalidArgument("--db needs a file name");
      flags.db_file = std::filesystem::path(std::string(*value));
      have_db = true;
    } else if (name == "--listen") {
      TS_RETURN_IF_ERROR(ParseListen(*value, flags));
    } else if (name == "--tls-cert" || name == "--tls-key") {
      if (value->empty()) return Status::InvalidArgument(std::string(name) + " needs a file name");
      (name == "--tls-cert" ? flags.tls_cert_file : flags.tls_key_file) = std::filesystem::path(std::string(*value));
    } else if (name == "--tokens") {
      if (value->empty()) return Status::InvalidArgument("--tokens needs a file name");
      flags.tokens_file = std::filesystem::path(std::string(*value));
    } else {
      const auto n = ParseUnsigned(*value);
      if (!n || *n < 1 || *n > 256) {
        return Status::InvalidArgument("--threads: '" + std::string(*value) + "' is not a number from 1 to 256");
      }
      flags.worker_threads = static_cast<int>(*n);
    }
  }
  if (!have_db) return Status::InvalidArgument("--db FILE is required");
  if (flags.tls_cert_file.empty() != flags.tls_key_file.empty()) {
    return Status::InvalidArgument("--tls-cert and --tls-key go together");
  }
  if (flags.require_read_token && flags.tokens_file.empty()) {
    return Status::InvalidArgument("--require-read-token needs --tokens FILE (else nobody could read)");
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
