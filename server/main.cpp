// tunnelsight-server: parses flags (and the --config file), loads the access tokens, starts the
// wired server (ts/server/server.h), prints "listening on HOST:PORT" on stdout, logs every event to
// stderr as one line with its level (ts/net/request_log.h), rereads the tokens file on SIGHUP
// (keeping the old table when the new one is refused; closing the open connections whose token was
// withdrawn), and shuts down cleanly on SIGINT or SIGTERM
// (exit 0). At start it raises the soft open-files limit to the hard one and derives the default
// connection limit from it; the limits' flags become net::SessionOptions (budgets shared by all). Exit status: 0 after
// a signal, 1 when the server cannot start (bad database, busy port, a token file that is unreadable, malformed or not
// private), 2 for a usage error.
#include <malloc.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string_view>
#include <vector>

#include "ts/cmdline/report.h"
#include "ts/mutex.h"
#include "ts/net/asio.h"
#include "ts/net/request_log.h"
#include "ts/server/flags.h"
#include "ts/server/limits.h"
#include "ts/server/server.h"
#include "ts/transport/tls_context.h"
#include "tunnelsight.pb.h"

namespace {

using ts::net::LogLevel;

void Log(LogLevel level, std::string_view message) {
  ts::net::StderrLogSink()(ts::net::FormatLogEvent(level, message));
}

// The tokens every Hello is checked against, replaced whole when SIGHUP rereads the file.
// Thread-safe: connections authenticate on network threads while the signal thread replaces it.
class CurrentAccess {
 public:
  explicit CurrentAccess(ts::auth::AccessPolicy policy)
      : policy_(std::make_shared<const ts::auth::AccessPolicy>(std::move(policy))) {}
  std::shared_ptr<const ts::auth::AccessPolicy> get() const {
    ts::MutexLock lock(mutex_);
    return policy_;
  }
  void Replace(ts::auth::AccessPolicy policy) {
    auto next = std::make_shared<const ts::auth::AccessPolicy>(std::move(policy));
    ts::MutexLock lock(mutex_);
    policy_ = std::move(next);
  }

 private:
  mutable ts::Mutex mutex_;
  std::shared_ptr<const ts::auth::AccessPolicy> policy_ GUARDED_BY(mutex_);
};

std::size_t TokenCount(const ts::auth::AccessPolicy& policy) { return policy.tokens ? policy.tokens->size() : 0; }

int Run(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  ts::cmdline::Refusal refusal{};
  auto flags = ts::server::ParseFlags(args, &refusal);
  if (!flags.ok()) return ts::cmdline::Refuse("tunnelsight-server", flags.status(), refusal, ts::server::Usage());
  if (flags->help) {
    std::cout << ts::server::Usage();
    return 0;
  }

  // Signals are caught from here on: one that arrives while the server starts is queued.
  boost::asio::io_context signal_io;
  boost::asio::signal_set signals(signal_io, SIGINT, SIGTERM, SIGHUP);

  auto loaded = ts::server::LoadAccessPolicy(*flags);
  if (!loaded.ok()) {
    Log(LogLevel::kError, loaded.status().message());
    return 1;
  }
  auto access = std::make_shared<CurrentAccess>(std::move(loaded).value());
  if (!flags->config_file.empty()) Log(LogLevel::kInfo, "settings read from " + flags->config_file.string());

  // Buffers of a megabyte or more (replies, frames, unfinished messages) are mapped on their own
  // and go back to the system when freed: with glibc's default (a threshold that grows to the
  // largest block freed, up to 32 MiB) they stay in the heap of the thread that made them, and the
  // server keeps what a burst of never-read replies took long after those clients left.
  (void)::mallopt(M_MMAP_THRESHOLD, 1 << 20);
  const std::uint64_t open_files = ts::server::RaiseOpenFileLimit();

  ts::server::ServerConfig config;
  config.session.max_connections = flags->max_connections;  // 0: Server::Start derives it from open_files
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  config.session.message_timeout = std::chrono::seconds(flags->message_timeout_s);
  config.session.unauthenticated_timeout = std::chrono::seconds(flags->unauthenticated_timeout_s);
  config.session.max_string_bytes = flags->max_string_bytes;
  config.session.max_queued_bytes = flags->max_queued_mib_per_connection * kMiB;
  config.session.inbound_budget =
      std::make_shared<ts::net::ByteBudget>(flags->max_buffered_mib * kMiB, "--max-buffered-mib");
  config.session.outbound_budget = std::make_shared<ts::net::ByteBudget>(flags->max_queued_mib * kMiB, "--max-queued-mib");
  // Every Hello's token is checked against --tokens (and --require-read-token).
  config.session.authenticate = [access](std::string_view token) { return access->get()->Authenticate(token); };
  config.db_file = flags->db_file;
  config.create_db = flags->create_db;
  config.host = flags->host;
  config.port = flags->port;
  config.worker_threads = flags->worker_threads;
  if (flags->http_port) config.http = ts::server::ServerConfig::Endpoint{flags->http_host, *flags->http_port};
  config.web_root = flags->web_root;
  if (flags->metrics_port)
    config.metrics = ts::server::ServerConfig::Endpoint{flags->metrics_host, *flags->metrics_port};
  if (!flags->tls_cert_file.empty()) {
    auto tls = ts::transport::ServerTlsContext(flags->tls_cert_file, flags->tls_key_file);
    if (!tls.ok()) {
      Log(LogLevel::kError, tls.status().message());
      return 1;
    }
    config.session.tls = std::move(tls).value();
  }
  config.session.log = ts::net::StderrLogSink();
  auto server = ts::server::Server::Start(std::move(config));
  if (!server.ok()) {
    Log(LogLevel::kError, server.status().message());
    return 1;
  }
  std::cout << "listening on " << (*server)->address() << std::endl;
  // The further listeners, one log line each, in the same words as the contract above.
  if (!(*server)->http_address().empty())
    Log(LogLevel::kInfo, "http on " + (*server)->http_address() + " (the web page, WebSocket clients at /ws)");
  if (!(*server)->metrics_address().empty())
    Log(LogLevel::kInfo, "metrics on " + (*server)->metrics_address() + " (GET /metrics)");
  Log(LogLevel::kInfo, "listening on " + (*server)->address() + ", at most " +
                           std::to_string((*server)->max_connections()) + " connections (open-files limit " +
                           std::to_string(open_files) + ")");
  // Who can reach it, said plainly at start (stderr: stdout's first line is the contract above).
  boost::system::error_code address_ec;
  const auto bound = boost::asio::ip::make_address(flags->host, address_ec);
  const bool tls = !flags->tls_cert_file.empty();
  if (!address_ec && bound.is_loopback()) {
    Log(LogLevel::kInfo, "bound to the loopback address " + flags->host +
                             ": only this machine can connect (--listen 0.0.0.0:PORT serves the network)" +
                             (tls ? "; TLS only" : ""));
  } else {
    Log(tls ? LogLevel::kInfo : LogLevel::kWarn,
        "bound to " + flags->host + ": other machines can connect" +
            (tls ? "; TLS only" : "; plain TCP: tokens and data travel unencrypted (--tls-cert/--tls-key)") +
            (flags->tokens_file.empty() ? "; without --tokens nobody can write, and anyone can read" : ""));
  }

  // SIGHUP rereads --tokens: new connections are checked against the new table, and open ones again
  // (a withdrawn token's connection is told so and closed); a refused file keeps the old one (and
  // says why).
  int received = 0;
  std::function<void()> wait_for_signal = [&] {
    signals.async_wait([&](const boost::system::error_code& ec, int signal) {
      if (ec) return;
      if (signal != SIGHUP) {
        received = signal;
        return;
      }
      if (flags->tokens_file.empty()) {
        Log(LogLevel::kInfo, "SIGHUP: no --tokens file to reread");
      } else if (auto reread = ts::server::LoadAccessPolicy(*flags); !reread.ok()) {
        Log(LogLevel::kError, "SIGHUP: " + reread.status().message() + "; the previous tokens stay in force");
      } else {
        const std::size_t count = TokenCount(*reread);
        access->Replace(std::move(reread).value());
        (*server)->ReauthenticateAll();
        Log(LogLevel::kInfo,
            "SIGHUP: reread " + flags->tokens_file.string() + ": " + std::to_string(count) +
                " tokens; new connections use them, and open ones whose token was withdrawn are closed");
      }
      wait_for_signal();
    });
  };
  wait_for_signal();
  signal_io.run();
  Log(LogLevel::kInfo, std::string(received == SIGINT ? "SIGINT" : "SIGTERM") + ", shutting down");
  (*server)->Shutdown();
  Log(LogLevel::kInfo, "stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  GOOGLE_PROTOBUF_VERIFY_VERSION;
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    Log(LogLevel::kError, std::string("unexpected exception: ") + e.what());
    return 1;
  }
}
