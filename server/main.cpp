// tunnelsight-server: parses flags, loads the access tokens, starts the wired server
// (ts/server/server.h), prints "listening on HOST:PORT", and shuts down cleanly on SIGINT or SIGTERM
// (exit 0). Exit status: 0 after a signal, 1 when the server cannot start (bad database, busy port,
// a token file that is unreadable, malformed or not private), 2 for a usage error.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string_view>
#include <vector>

#include "ts/net/asio.h"
#include "ts/net/request_log.h"
#include "ts/server/flags.h"
#include "ts/server/server.h"
#include "ts/transport/tls_context.h"
#include "tunnelsight.pb.h"

namespace {

int Run(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  auto flags = ts::server::ParseFlags(args);
  if (!flags.ok()) {
    std::cerr << "tunnelsight-server: " << flags.status().message() << "\n" << ts::server::Usage();
    return 2;
  }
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

  ts::server::ServerConfig config;
  // Every Hello's token is checked against --tokens (and --require-read-token).
  config.session.authenticate = [policy = std::make_shared<const ts::auth::AccessPolicy>(std::move(access).value())](
                                    std::string_view token) { return policy->Authenticate(token); };
  config.db_file = flags->db_file;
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
