// Clients for the server's web listeners, for the tests: a WebSocket connection to /ws that sends and
// receives Envelopes (one binary message each), plain or TLS, and a one-request HTTP client. Every
// wait is bounded (a timeout reads as nullopt), so a broken server fails a test rather than hanging it.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ts/proto/framing.h"

namespace ts::testing {

namespace v1 = ::tunnelsight::v1;

class WebSocketClient {
 public:
  // Connects to 127.0.0.1:port and upgrades at `target`; connected() says whether that worked.
  // `ca_file` set: over TLS (wss), trusting that certificate. `origin` set: sent as a browser does.
  explicit WebSocketClient(std::uint16_t port, std::string ca_file = "", std::string target = "/ws",
                           std::string origin = "");
  ~WebSocketClient();
  WebSocketClient(const WebSocketClient&) = delete;
  WebSocketClient& operator=(const WebSocketClient&) = delete;

  bool connected() const { return connected_; }
  const std::string& error() const { return error_; }
  bool Send(const v1::Envelope& envelope);
  bool SendBinary(const std::string& bytes);
  bool SendText(const std::string& text);
  // Sends Hello (version 1, `token`) and returns the reply.
  std::optional<v1::Envelope> Greet(const std::string& token = "");
  // The next message; nullopt on timeout, close, or a message that is not an Envelope.
  std::optional<v1::Envelope> Receive(std::chrono::milliseconds timeout = std::chrono::seconds(5));
  // Whether the server closes the WebSocket (a close frame or the end of the stream) within `timeout`.
  bool Closed(std::chrono::milliseconds timeout = std::chrono::seconds(5));

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool connected_ = false;
  std::string error_;
};

struct HttpReply {
  int status = 0;  // 0: no answer
  std::string content_type;
  std::string cache_control;
  std::string content_length;  // as sent, "" when absent
  std::string body;
};

// One request (`method` "GET", "HEAD", "POST") for `target`, sent as is, to 127.0.0.1:port.
HttpReply HttpRequest(std::uint16_t port, const std::string& method, const std::string& target);

}  // namespace ts::testing
