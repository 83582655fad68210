// tunnelsight-server: parses flags, loads the access tokens, starts the wired server
// (ts/server/server.h), prints "listening on HOST:PORT", and shuts down cleanly on SIGINT or SIGTERM
// (exit 0). At start it raises the soft open-files limit to the hard one and derives the default
// connection limit from it; the limits' flags become net::SessionOptions (budgets shared by all). Exit status: 0 after a signal, 1 when the server cannot start (bad database, busy port,
// a token file that is unreadable, malformed or not private), 2 for a usage error.
#include <malloc.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string_view>
#include <vector>

#include "ts/cmdline/report.h"
#include "ts/net/asio.h"
#include "ts/net/request_log.h"
#include "ts/server/flags.h"
#include "ts/server/limits.h"
#include "ts/server/server.h"
#include "ts/transport/tls_context.h"
#include "tunnelsight.pb.h"

namespace {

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
  boost::asio::signal_set signals(signal_io, SIGINT, SIGTERM);

  auto access = ts::server::LoadAccessPolicy(*flags);
  if (!access.ok()) {
    std::cerr << "tunnelsight-server: " << access.status().message() << "\n";
    return 1;
  }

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
  config.session.authenticate = [policy = std::make_shared<const ts::auth::AccessPolicy>(std::move(access).value())](
                                    std::string_view token) { return policy->Authenticate(token); };
  config.db_file = flags->db_file;
  config.create_db = flags->create_db;
  config.host = flags->host;
  config.port = flags->port;
  config.worker_threads = flags->worker_threads;
  if (!flags->tls_cert_file.empty()) {
    auto tls = ts::transport::ServerTlsContext(flags->tls_cert_file, flags->tls_key_file);
    if (!tls.ok()) {
      std::cerr << "tunnelsight-server: " << tls.status().message() << "\n";
      return 1;
    }
    config.session.tls = std::move(tls).value();
  }
  config.session.log = ts::net::StderrLogSink();
  auto server = ts::server::Server::Start(std::move(config));
  if (!server.ok()) {
    std::cerr << "tunnelsight-server: " << server.status().message() << "\n";
    return 1;
  }
  std::cout << "listening on " << (*server)->address() << std::endl;
  std::cerr << "tunnelsight-server: at most " << (*server)->max_connections() << " connections (open-files limit "
            << open_files << ")\n";
  // Who can reach it, said plainly at start (stderr: stdout's first line is the contract above).
  boost::system::error_code address_ec;
  const auto bound = boost::asio::ip::make_address(flags->host, address_ec);
  const bool tls = !flags->tls_cert_file.empty();
  if (!address_ec && bound.is_loopback()) {
    std::cerr << "tunnelsight-server: bound to the loopback address " << flags->host
              << ": only this machine can connect (--listen 0.0.0.0:PORT serves the network)"
              << (tls ? "; TLS only" : "") << "\n";
  } else {
    std::cerr << "tunnelsight-server: bound to " << flags->host << ": other machines can connect"
              << (tls ? "; TLS only" : "; plain TCP: tokens and data travel unencrypted (--tls-cert/--tls-key)")
              << (flags->tokens_file.empty() ? "; without --tokens nobody can write, and anyone can read" : "")
              << "\n";
  }

  int received = 0;
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (!ec) received = signal;
  });
  signal_io.run();
  std::cerr << "tunnelsight-server: " << (received == SIGINT ? "SIGINT" : "SIGTERM") << ", shutting down\n";
  (*server)->Shutdown();
  std::cerr << "tunnelsight-server: stopped\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  GOOGLE_PROTOBUF_VERIFY_VERSION;
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "tunnelsight-server: " << e.what() << "\n";
    return 1;
  }
}
