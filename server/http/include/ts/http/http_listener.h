// A small HTTP/1.1 server (Boost.Beast) on its own address, on the io_context threads it is given:
// static files from a root folder (GET and HEAD; ts/http/static_files.h), extra GET routes given as
// callbacks (e.g. /metrics), and a WebSocket upgrade at /ws whose connection is handed over as a
// ts::net::SessionTransport (one binary message per Envelope), so that the server runs its usual
// Session on it. With a TLS context the port speaks only HTTPS/WSS; a plain-text request there is
// answered "400: this server speaks HTTPS".
//
// A /ws upgrade from a browser page of another site (an Origin that is not the request's Host) is
// refused 403: another site's page must not reach the server through a user's browser.
// Answers: 404 (no such file, or no route), 403 (a path out of the root), 405 (a method other than
// GET/HEAD, with Allow), 413 (headers over 16 KiB or a body over 64 KiB), 400 (a bad request), 426
// (/ws without an upgrade), 503 (more than max_connections open), each with a one-line text body. A request must arrive
// within 30 s (keep-alive connections idle longer are closed).
//
// Thread-safety: Open, Start and Close may be called from any thread; each connection runs on a
// strand of its own; the callbacks (routes, websocket) are called on those strands, concurrently for
// different connections, and must be thread-safe and quick. The io_context must outlive the
// listener and its connections (join its threads first).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "ts/net/asio.h"
#include "ts/net/listener.h"
#include "ts/net/session_transport.h"
#include "ts/proto/framing.h"
#include "ts/status.h"

namespace ts::http {

// An extra GET (and HEAD) route: its Content-Type and a callback making the body.
struct Route {
  std::string content_type;
  std::function<std::string()> body;
};

struct HttpOptions {
  // The folder of the static files; empty: none (every path without a route is 404).
  std::filesystem::path static_root;
  // The body of a 404 when static_root does not exist (say how to install the page); empty: plain 404.
  std::string missing_root_hint;
  // Exact paths ("/metrics"), tried before the static files.
  std::map<std::string, Route, std::less<>> routes;
  // Set: GET /ws with an Upgrade becomes a WebSocket, handed over once its handshake is done.
  std::function<void(std::shared_ptr<net::SessionTransport>)> websocket;
  // A WebSocket message's payload, at most (larger ones are refused through ReadDone's `refused`).
  std::size_t max_message_bytes = proto::kMaxMessageBytes;
  // Set: HTTPS and WSS only.
  std::shared_ptr<boost::asio::ssl::context> tls;
  // Told of accept failures (at most a line a second); may be empty.
  net::LogSink log;
  // HTTP connections (TLS handshakes included) open at once, at most; 0: no limit. Beyond it a
  // plain-text client gets "503 too many connections" and the close, a TLS one the close, so that a
  // flood of idle page connections cannot take the descriptors the server's clients need. (An
  // upgraded WebSocket counts with the server's sessions instead, under --max-connections.)
  std::size_t max_connections = 0;
};

class HttpListener {
 public:
  // Binds and listens on `endpoint` (port 0: any free port); kUnavailable naming the endpoint and
  // `what` ("--http") when that fails. Nothing is accepted before Start.
  static Result<std::shared_ptr<HttpListener>> Open(boost::asio::io_context& io,
                                                    const boost::asio::ip::tcp::endpoint& endpoint, HttpOptions options,
                                                    const std::string& what);

  void Start();
  // Stops accepting and closes every HTTP connection not yet upgraded (WebSocket sessions are the
  // session registry's to close).
  void Close();

  // The bound endpoint, with the real port when 0 was asked for.
  const boost::asio::ip::tcp::endpoint& local_endpoint() const { return accepting_->local_endpoint(); }

  struct Connections;                                               // the open HTTP connections, for Close
  explicit HttpListener(std::shared_ptr<Connections> connections);  // use Open
  ~HttpListener();

 private:
  std::shared_ptr<Connections> connections_;
  std::shared_ptr<net::Listener> accepting_;  // the accept loop; each socket becomes a connection
};

}  // namespace ts::http
