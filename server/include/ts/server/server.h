// The running server, wired: the experiment store, the service and the stream server (scenes,
// playback, shared sessions; ts/stream/stream_server.h) on two worker pools, one for requests and
// one for streaming (SQLite and interpolation never run on network threads), and the network layer
// on its own io_context threads, with a second io_context whose threads write the streaming
// keyframes (so that the network threads stay free for requests and replies).
// main and the integration tests start it the same way, through Server::Start.
//
// Shutdown (Shutdown, or destruction): close the listening socket, let every session finish the
// replies it is computing (at most shutdown_grace; streams stop at once), close the rest, stop the
// scenes' ticker, join the workers, then the network threads (stopping the io_context only if they
// have not finished after a further grace), then the keyframe writers.
//
// Thread-safety: Start and Shutdown from one controlling thread; port() and address() from any.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "ts/net/session.h"
#include "ts/status.h"
#include "ts/stream/stream_server.h"

namespace ts::server {

struct ServerConfig {
  std::filesystem::path db_file;   // must exist and be tunnelsight's, unless create_db
  // Make db_file a new database when it is missing or empty (--create-db); a foreign one is refused.
  bool create_db = false;
  std::string host = "127.0.0.1";  // a literal address
  std::uint16_t port = 7420;       // 0: any free port, see port()
  int worker_threads = 0;          // threads of each worker pool; 0: one per hardware thread, at least 2
  int io_threads = 2;              // network threads
  // Threads that write streaming keyframes (net::SessionOptions::bulk_io), each running an
  // io_context of its own (no hand-off between writers); 0: the network threads write them too
  // (and session.bulk_io is ignored: the server sets it).
  int write_threads = 2;
  std::chrono::milliseconds shutdown_grace{5'000};
  // server_version is filled in when left at its default; unset budgets and max_connections get
  // the defaults of ts/server/limits.h.
  net::SessionOptions session;
  stream::StreamOptions stream;  // scene limits, frame cache size, scenes and sessions per connection
  // Further listeners, each off unless set: the web page and WebSocket clients (--http, docs/web.md,
  // serving the files under web_root) and the Prometheus metrics (--metrics, docs/operations.md).
  struct Endpoint {
    std::string host;        // a literal address
    std::uint16_t port = 0;  // 0: any free port
  };
  std::optional<Endpoint> http;
  std::filesystem::path web_root;
  std::optional<Endpoint> metrics;
};

class Server {
 public:
  // Opens the database, binds and starts serving. kNotFound when db_file does not exist (and not
  // create_db), the store's error when it cannot be opened (kUnavailable when another server holds
  // it: the store is opened exclusively), kInvalidArgument for a host that is not an address,
  // kUnavailable when the endpoint cannot be bound. Each message is one line naming the file or
  // the endpoint.
  static Result<std::unique_ptr<Server>> Start(ServerConfig config);

  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Connections served at once, at most (the config's, or the default the open-files limit allows).
  std::size_t max_connections() const;
  // The bound port (the real one when 0 was asked for).
  std::uint16_t port() const;
  // "HOST:PORT" as bound, e.g. "127.0.0.1:7420".
  std::string address() const;
  // The web listener (config.http) and the metrics listener (config.metrics) as bound, "HOST:PORT";
  // "" when off.
  std::string http_address() const;
  std::string metrics_address() const;
  // The server's metrics now in Prometheus' text format 0.0.4 (ts/metrics/prometheus.h, served with
  // metrics::kPrometheusContentType; docs/metrics.md lists them): the same snapshot as
  // ServerStatusReply plus the request latency histograms. Asks no store and blocks on nothing long:
  // callable from any thread, network threads included, until Shutdown.
  std::string MetricsText() const;
  // Every open connection checks its token again (net::Session::Reauthenticate) with the server's
  // authenticate function, once the tokens it reads have changed (SIGHUP). Any thread.
  void ReauthenticateAll();
  // Stops as described above and returns when every thread has been joined. Idempotent.
  void Shutdown();

 private:
  struct Impl;
  explicit Server(std::unique_ptr<Impl> impl);
  // Opens and starts the listeners of config.http and config.metrics.
  Status StartWeb();
  std::unique_ptr<Impl> impl_;
};

}  // namespace ts::server
