#include "ts/server/flags.h"

#include <CLI/CLI.hpp>
#include <utility>

#include "ts/cmdline/values.h"
#include "ts/proto/host_port.h"
#include "ts/server/config_file.h"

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
Status StoreHostPort(std::string_view text, std::string& host, std::uint16_t& port) {
  auto parsed = proto::ParseHostPort(text);
  if (!parsed.ok()) return cmdline::NotA(text, "HOST:PORT");
  host = std::move(parsed->first);
  port = parsed->second;
  return Status::Ok();
}

Status StoreOptionalHostPort(std::string_view text, std::string& host, std::optional<std::uint16_t>& port) {
  std::uint16_t parsed_port = 0;
  TS_RETURN_IF_ERROR(StoreHostPort(text, host, parsed_port));
  port = parsed_port;
  return Status::Ok();
}

// `db_required`: false while the config file's settings are read (the file need not name the
// database when the command line does) and when the file named it.
void Declare(CLI::App& app, Flags& flags, bool db_required = true) {
  using cmdline::AddOption;
  app.name("tunnelsight-server");
  app.description("Serves one experiment database to tunnelsight clients (proto/README.md).");
  const auto file = cmdline::Text("a file name");
  AddOption(app, "--config", "FILE", flags.config_file, file,
            "settings from this TOML file (e.g. /etc/tunnelsight/server.toml): each key is an\n"
            "option below without its dashes; options given here override it");
  auto* db = AddOption(app, "--db", "FILE", flags.db_file, file,
                       "the experiment database (create it with `tunnelsight import`)");
  if (db_required) db->required();
  AddOption(
      app, "--listen", "HOST:PORT",
      [&flags](std::string_view text) { return StoreHostPort(text, flags.host, flags.port); },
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
  AddOption(
      app, "--http", "HOST:PORT",
      [&flags](std::string_view text) { return StoreOptionalHostPort(text, flags.http_host, flags.http_port); },
      "also serve the web page and WebSocket clients here (docs/web.md; default: off)");
  AddOption(app, "--web-root", "DIR", flags.web_root, cmdline::Text("a folder name"),
            "the web page's files for --http (default: the install's share/tunnelsight/web)");
  AddOption(
      app, "--metrics", "HOST:PORT",
      [&flags](std::string_view text) { return StoreOptionalHostPort(text, flags.metrics_host, flags.metrics_port); },
      "serve Prometheus metrics at http://HOST:PORT/metrics (docs/operations.md; default: off)");
  for (const Limit& l : kLimits) {
    AddOption(app, l.flag, l.metavar, flags.*(l.field), cmdline::Whole<unsigned>(NumberFrom(l.min, l.max), l.min, l.max), l.description)
        ->group("Limits (proto/README.md, \"Timeouts and flow control\"); a refusal names its flag");
  }
  app.footer("Stops cleanly on SIGINT or SIGTERM; SIGHUP rereads the --tokens file.");
}

// The value of --config in `args` ("--config FILE" or "--config=FILE"), empty without one. The
// full parse checks the rest; this only finds which file to read first.
std::filesystem::path ConfigFileIn(std::span<const std::string_view> args) {
  std::filesystem::path found;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--") break;
    if (args[i] == "--config" && i + 1 < args.size())
      found = std::string(args[++i]);
    else if (args[i].starts_with("--config="))
      found = std::string(args[i].substr(9));
  }
  return found;
}

// Options whose value is a file or folder: relative in the config file means beside the file.
constexpr std::pair<std::string_view, std::filesystem::path Flags::*> kPathOptions[] = {
    {"--db", &Flags::db_file},           {"--tokens", &Flags::tokens_file}, {"--tls-cert", &Flags::tls_cert_file},
    {"--tls-key", &Flags::tls_key_file}, {"--web-root", &Flags::web_root},
};

// The config file's settings applied to `flags`, each parsed as its option would be. An error names
// the file, the key's line and the key, in the option's own words without its dashes.
Status ApplyConfigFile(const std::filesystem::path& file, Flags& flags) {
  auto settings = ReadConfigFile(file);
  if (!settings.ok()) return settings.status();
  for (const ConfigSetting& setting : *settings) {
    const std::string key = setting.flag.substr(2);
    const std::string where = file.string() + ":" + std::to_string(setting.line) + ": " + key;
    std::vector<std::string_view> args{setting.flag};
    for (const auto& v : setting.value) args.push_back(v);
    auto parsed = cmdline::Parse([&flags](CLI::App& app) { Declare(app, flags, false); }, args);
    if (!parsed.ok()) {
      std::string why = parsed.status().message();
      if (why.starts_with("unknown flag"))
        return Status::InvalidArgument(where +
                                       ": not a setting (the keys are tunnelsight-server's options without "
                                       "their dashes: tunnelsight-server --help)");
      if (why.starts_with(setting.flag + ": "))
        why.erase(0, setting.flag.size() + 2);
      else if (why.starts_with(setting.flag))
        why.erase(0, setting.flag.size());
      return Status::InvalidArgument(where + ": " + why);
    }
    if (*parsed == cmdline::Parsed::kHelp) return Status::InvalidArgument(where + ": not a setting");
    for (const auto& [flag, field] : kPathOptions) {
      if (setting.flag == flag && (flags.*field).is_relative()) flags.*field = file.parent_path() / (flags.*field);
    }
  }
  return Status::Ok();
}

}  // namespace

std::string Usage() {
  Flags unused;
  return cmdline::Help([&unused](CLI::App& app) { Declare(app, unused); });
}

Result<Flags> ParseFlags(std::span<const std::string_view> args, cmdline::Refusal* refusal) {
  Flags flags;
  if (const auto config = ConfigFileIn(args); !config.empty()) {
    if (auto applied = ApplyConfigFile(config, flags); !applied.ok()) {
      if (refusal) *refusal = cmdline::Refusal::kValue;
      return Status::InvalidArgument("--config: " + applied.message());
    }
  }
  const bool db_required = flags.db_file.empty();
  auto parsed =
      cmdline::Parse([&flags, db_required](CLI::App& app) { Declare(app, flags, db_required); }, args, refusal);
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
