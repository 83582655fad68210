#include "ts/http/http_listener.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <map>
#include <string>
#include <utility>

#include "beast.h"
#include "http_connection.h"
#include "ts/http/static_files.h"
#include "ts/mutex.h"
#include "websocket_transport.h"

namespace ts::http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = asio::ip::tcp;

struct HttpListener::Connections {
  ts::Mutex mu;
  std::map<const internal::Closable*, std::weak_ptr<internal::Closable>> open GUARDED_BY(mu);
  bool closed GUARDED_BY(mu) = false;
  // Accepted sockets not yet closed (connections, TLS handshakes, refusals being written): what
  // HttpOptions::max_connections bounds.
  std::atomic<std::size_t> sockets{0};
};

namespace internal {

bool Track(HttpListener::Connections& set, const std::shared_ptr<Closable>& closable) {
  ts::MutexLock lock(set.mu);
  if (set.closed) return false;
  set.open[closable.get()] = closable;
  return true;
}

void Forget(HttpListener::Connections& set, const Closable* closable) {
  ts::MutexLock lock(set.mu);
  set.open.erase(closable);
}

namespace {

using TlsStream = beast::ssl_stream<beast::tcp_stream>;

// A connection on a TLS port: a TLS client is served over TLS; a plain-text one is told in plain text.
class TlsDetector : public std::enable_shared_from_this<TlsDetector> {
 public:
  TlsDetector(tcp::socket socket, std::shared_ptr<const HttpOptions> options,
              std::shared_ptr<HttpListener::Connections> connections, std::shared_ptr<void> counted)
      : stream_(std::move(socket)),
        options_(std::move(options)),
        connections_(std::move(connections)),
        counted_(std::move(counted)) {}

  void Start() {
    stream_.expires_after(kWebSocketHandshakeTimeout);
    beast::async_detect_ssl(stream_, buffer_,
                            [self = shared_from_this()](const boost::system::error_code& ec, bool tls) {
                              if (ec) return;
                              if (tls) {
                                self->Handshake();
                              } else {
                                self->RefusePlainText();
                              }
                            });
  }

 private:
  void Handshake() {
    auto tls = std::make_shared<TlsStream>(std::move(stream_), *options_->tls);
    tls->async_handshake(asio::ssl::stream_base::server, buffer_.data(),
                         [self = shared_from_this(), tls](const boost::system::error_code& ec, std::size_t used) {
                           if (ec) return;
                           self->buffer_.consume(used);
                           std::make_shared<HttpConnection<TlsStream>>(std::move(*tls), std::move(self->buffer_),
                                                                       self->options_, self->connections_,
                                                                       std::move(self->counted_))
                               ->Start();
                         });
  }
  void RefusePlainText() {
    static const std::string kBody = "this server speaks HTTPS: use https:// (and wss:// for /ws)\n";
    static const std::string kResponse =
        "HTTP/1.1 400 Bad Request\r\nContent-Type: text/plain; charset=utf-8\r\n"
        "Connection: close\r\nContent-Length: " +
        std::to_string(kBody.size()) + "\r\n\r\n" + kBody;
    asio::async_write(stream_, asio::buffer(kResponse),
                      [self = shared_from_this()](const boost::system::error_code&, std::size_t) {
                        beast::error_code ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                      });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::shared_ptr<const HttpOptions> options_;
  std::shared_ptr<HttpListener::Connections> connections_;
  std::shared_ptr<void> counted_;  // the socket's place in HttpOptions::max_connections
};

}  // namespace

void RefuseFull(tcp::socket socket, bool tls, std::size_t limit, std::shared_ptr<void> counted) {
  auto refused = std::make_shared<tcp::socket>(std::move(socket));
  if (tls) {  // no TLS handshake is spent on a refusal: the client sees the close
    beast::error_code ignored;
    refused->close(ignored);
    return;
  }
  const std::string body = "too many connections: this server serves at most " + std::to_string(limit) +
                           " HTTP connections at once (--max-connections); try again later\n";
  auto response = std::make_shared<std::string>(
      "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain; charset=utf-8\r\nConnection: close\r\n"
      "Retry-After: 5\r\nContent-Length: " +
      std::to_string(body.size()) + "\r\n\r\n" + body);
  asio::async_write(*refused, asio::buffer(*response),
                    [refused, response, counted](const boost::system::error_code&, std::size_t) {
                      beast::error_code ignored;
                      refused->shutdown(tcp::socket::shutdown_send, ignored);
                      refused->close(ignored);
                    });
}

}  // namespace internal

HttpListener::HttpListener(std::shared_ptr<Connections> connections) : connections_(std::move(connections)) {}

HttpListener::~HttpListener() = default;

Result<std::shared_ptr<HttpListener>> HttpListener::Open(asio::io_context& io, const tcp::endpoint& endpoint,
                                                         HttpOptions options, const std::string& what) {
  auto listener = std::make_shared<HttpListener>(std::make_shared<Connections>());
  net::LogSink log = options.log;
  auto accepted = [options = std::make_shared<const HttpOptions>(std::move(options)),
                   connections = listener->connections_](tcp::socket socket) {
    boost::system::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
    // Counted until the socket closes: the count rides on the socket's last owner (below).
    const std::size_t before = connections->sockets.fetch_add(1);
    auto uncount = std::shared_ptr<void>(nullptr, [connections](void*) { connections->sockets.fetch_sub(1); });
    if (options->max_connections != 0 && before >= options->max_connections) {
      internal::RefuseFull(std::move(socket), options->tls != nullptr, options->max_connections, std::move(uncount));
      return;
    }
    if (options->tls) {
      std::make_shared<internal::TlsDetector>(std::move(socket), options, connections, std::move(uncount))->Start();
    } else {
      std::make_shared<internal::HttpConnection<beast::tcp_stream>>(
          beast::tcp_stream(std::move(socket)), beast::flat_buffer(), options, connections, std::move(uncount))
          ->Start();
    }
  };
  auto accepting = net::Listener::Open(io, endpoint, std::move(accepted), std::move(log), what);
  if (!accepting.ok()) return accepting.status();
  listener->accepting_ = std::move(accepting).value();
  return listener;
}

void HttpListener::Start() { accepting_->Start(); }

void HttpListener::Close() {
  accepting_->Close();
  std::vector<std::shared_ptr<internal::Closable>> open;
  {
    ts::MutexLock lock(connections_->mu);
    connections_->closed = true;
    for (const auto& [key, weak] : connections_->open) {
      if (auto c = weak.lock()) open.push_back(std::move(c));
    }
  }
  for (const auto& c : open) c->CloseSoon();
}

}  // namespace ts::http
