// One HTTP/1.1 connection of an HttpListener (ts/http/http_listener.h), plain or TLS: reads requests
// one at a time and answers each (a route, a static file, an error), keeping the connection alive as
// the client asks, until it hands a /ws upgrade over to a WebSocketTransport.
//
// Internal to ts::http. Thread-safety: on the connection's strand, except CloseSoon (any thread).
// Lifetime: shared; pending operations hold it.
#pragma once

#include <memory>
#include <optional>

#include "beast.h"
#include "ts/http/http_listener.h"

namespace ts::http::internal {

// What HttpListener::Close closes: a connection not yet upgraded.
class Closable {
 public:
  virtual ~Closable() = default;
  virtual void CloseSoon() = 0;
};

// Answers a socket beyond HttpOptions::max_connections (503 in plain text, or the close on a TLS
// port) and closes it; `counted` is released with the socket.
void RefuseFull(boost::asio::ip::tcp::socket socket, bool tls, std::size_t limit, std::shared_ptr<void> counted);

// Registers `closable` with the listener's set (false: the listener is closed already) and forgets it.
bool Track(HttpListener::Connections& set, const std::shared_ptr<Closable>& closable);
void Forget(HttpListener::Connections& set, const Closable* closable);

template <class Stream>  // boost::beast::tcp_stream, or beast::ssl_stream of one
class HttpConnection final : public Closable, public std::enable_shared_from_this<HttpConnection<Stream>> {
 public:
  HttpConnection(Stream stream, boost::beast::flat_buffer buffer, std::shared_ptr<const HttpOptions> options,
                 std::shared_ptr<HttpListener::Connections> connections, std::shared_ptr<void> counted)
      : stream_(std::move(stream)),
        buffer_(std::move(buffer)),
        options_(std::move(options)),
        connections_(std::move(connections)),
        counted_(std::move(counted)) {}
  ~HttpConnection() override { Forget(*connections_, this); }

  void Start() {
    if (!Track(*connections_, this->shared_from_this())) return;
    DoRead();
  }
  void CloseSoon() override {
    boost::asio::post(stream_.get_executor(), [self = this->shared_from_this()] { self->Shutdown(); });
  }

 private:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;
  void DoRead();
  void OnRead(const boost::system::error_code& ec);
  void Answer(const Request& request);
  void Upgrade(Request request);
  template <class Body>
  void Send(boost::beast::http::response<Body> response);
  void SendText(boost::beast::http::status status, const Request* request, std::string text);
  void Shutdown();

  Stream stream_;
  boost::beast::flat_buffer buffer_;
  std::shared_ptr<const HttpOptions> options_;
  std::shared_ptr<HttpListener::Connections> connections_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  bool upgraded_ = false;
  std::shared_ptr<void> counted_;  // the socket's place in HttpOptions::max_connections
};

// Instantiated once each, in http_connection_plain.cpp and http_connection_tls.cpp.
extern template class HttpConnection<boost::beast::tcp_stream>;
extern template class HttpConnection<boost::beast::ssl_stream<boost::beast::tcp_stream>>;

}  // namespace ts::http::internal
