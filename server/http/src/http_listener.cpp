#include "ts/http/http_listener.h"

#include <algorithm>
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
};

namespace internal {
namespace {

constexpr std::chrono::seconds kRequestTimeout{30};
constexpr std::chrono::seconds kWriteTimeout{60};
constexpr std::uint32_t kMaxHeaderBytes = 16 * 1024;
constexpr std::uint64_t kMaxBodyBytes = 64 * 1024;
constexpr const char* kServerName = "tunnelsight-server";

std::string_view View(boost::beast::string_view text) { return {text.data(), text.size()}; }
std::string_view PathOf(boost::beast::string_view target) {
  return View(target).substr(0, View(target).find_first_of("?#"));
}

// Whether a WebSocket upgrade comes from this server's own page, or from no browser page at all (no
// Origin): a page of another site that a user has open must not reach the server through the user's
// browser (cross-site WebSocket hijacking). A proxy must pass Host on (docs/web-serving.md).
bool SameOrigin(std::string_view origin, std::string_view host) {
  if (origin.empty()) return true;
  const std::size_t scheme = origin.find("://");
  if (scheme == std::string_view::npos) return false;  // "null": a file or a sandboxed page
  const std::string_view authority = origin.substr(scheme + 3);
  auto lower = [](std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
  };
  return !host.empty() && lower(authority) == lower(host);
}

bhttp::status StatusOf(const Status& status) {
  switch (status.code()) {
    case StatusCode::kNotFound:
      return bhttp::status::not_found;
    case StatusCode::kPermissionDenied:
      return bhttp::status::forbidden;
    default:
      return bhttp::status::bad_request;
  }
}

}  // namespace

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

template <class Stream>
void HttpConnection<Stream>::DoRead() {
  parser_.emplace();
  parser_->header_limit(kMaxHeaderBytes);
  parser_->body_limit(kMaxBodyBytes);
  beast::get_lowest_layer(stream_).expires_after(kRequestTimeout);
  bhttp::async_read(
      stream_, buffer_, *parser_,
      [self = this->shared_from_this()](const boost::system::error_code& ec, std::size_t) { self->OnRead(ec); });
}

template <class Stream>
void HttpConnection<Stream>::OnRead(const boost::system::error_code& ec) {
  if (ec == bhttp::error::header_limit || ec == bhttp::error::body_limit) {
    SendText(bhttp::status::payload_too_large, nullptr,
             "request too large: headers at most 16 KiB, a body at most 64 KiB");
    return;
  }
  if (ec && ec.category() == bhttp::make_error_code(bhttp::error::end_of_stream).category() &&
      ec != bhttp::error::end_of_stream && ec != bhttp::error::partial_message) {
    SendText(bhttp::status::bad_request, nullptr, "bad request: " + ec.message());
    return;
  }
  if (ec) {
    Shutdown();  // the client left, or sent nothing in time
    return;
  }
  Request& request = parser_->get();
  if (beast::websocket::is_upgrade(request)) {
    if (PathOf(request.target()) == "/ws" && options_->websocket) {
      if (!SameOrigin(View(request[bhttp::field::origin]), View(request[bhttp::field::host]))) {
        SendText(bhttp::status::forbidden, &request,
                 "a WebSocket from another site's page is refused: Origin " +
                     std::string(View(request[bhttp::field::origin])) + " is not this server (Host " +
                     std::string(View(request[bhttp::field::host])) + ")");
        return;
      }
      Upgrade(parser_->release());
    } else {
      SendText(bhttp::status::not_found, &request,
               "no WebSocket at " + std::string(View(request.target())) + " (it is /ws)");
    }
    return;
  }
  Answer(request);
}

template <class Stream>
void HttpConnection<Stream>::Answer(const Request& request) {
  const bool head = request.method() == bhttp::verb::head;
  if (request.method() != bhttp::verb::get && !head) {
    bhttp::response<bhttp::string_body> response{bhttp::status::method_not_allowed, request.version()};
    response.set(bhttp::field::allow, "GET, HEAD");
    response.set(bhttp::field::content_type, "text/plain; charset=utf-8");
    response.body() = "method " + std::string(View(request.method_string())) + " not allowed: only GET and HEAD\n";
    response.keep_alive(request.keep_alive());
    response.prepare_payload();
    Send(std::move(response));
    return;
  }
  const std::string_view path = PathOf(request.target());
  if (auto route = options_->routes.find(path); route != options_->routes.end()) {
    bhttp::response<bhttp::string_body> response{bhttp::status::ok, request.version()};
    response.set(bhttp::field::content_type, route->second.content_type);
    response.set(bhttp::field::cache_control, "no-store");
    response.body() = route->second.body();
    response.keep_alive(request.keep_alive());
    response.prepare_payload();
    if (head) response.body().clear();  // Content-Length stays that of the body
    Send(std::move(response));
    return;
  }
  if (path == "/ws" && options_->websocket) {
    SendText(bhttp::status::upgrade_required, &request, "/ws is a WebSocket: connect with a WebSocket client");
    return;
  }
  if (options_->static_root.empty()) {
    SendText(bhttp::status::not_found, &request, "not found: " + std::string(path));
    return;
  }
  std::error_code fs_ec;
  if (!options_->missing_root_hint.empty() && !std::filesystem::is_directory(options_->static_root, fs_ec)) {
    SendText(bhttp::status::not_found, &request, options_->missing_root_hint);
    return;
  }
  auto file = ResolveStaticFile(options_->static_root, View(request.target()));
  if (!file.ok()) {
    SendText(StatusOf(file.status()), &request, file.status().message());
    return;
  }
  bhttp::file_body::value_type body;
  beast::error_code open_ec;
  body.open(file->path.c_str(), beast::file_mode::scan, open_ec);
  if (open_ec) {
    SendText(bhttp::status::not_found, &request, "cannot read " + std::string(path) + ": " + open_ec.message());
    return;
  }
  const auto size = body.size();
  auto label = [&](auto& response) {
    response.set(bhttp::field::content_type, file->content_type);
    response.set(bhttp::field::cache_control, file->cache_control);
    response.set("X-Content-Type-Options", "nosniff");
    response.content_length(size);
    response.keep_alive(request.keep_alive());
  };
  if (head) {
    bhttp::response<bhttp::empty_body> response{bhttp::status::ok, request.version()};
    label(response);
    Send(std::move(response));
    return;
  }
  bhttp::response<bhttp::file_body> response{std::piecewise_construct, std::make_tuple(std::move(body)),
                                             std::make_tuple(bhttp::status::ok, request.version())};
  label(response);
  Send(std::move(response));
}

template <class Stream>
void HttpConnection<Stream>::Upgrade(Request request) {
  upgraded_ = true;
  Forget(*connections_, this);  // the session registry closes it from now on
  auto transport = std::make_shared<WebSocketTransport<Stream>>(std::move(stream_), options_->max_message_bytes);
  transport->Accept(std::move(request), options_->websocket);
}

template <class Stream>
template <class Body>
void HttpConnection<Stream>::Send(bhttp::response<Body> response) {
  response.set(bhttp::field::server, kServerName);
  auto held = std::make_shared<bhttp::response<Body>>(std::move(response));
  beast::get_lowest_layer(stream_).expires_after(kWriteTimeout);
  bhttp::async_write(stream_, *held,
                     [self = this->shared_from_this(), held](const boost::system::error_code& ec, std::size_t) {
                       if (ec || held->need_eof()) {
                         self->Shutdown();
                         return;
                       }
                       self->DoRead();
                     });
}

template <class Stream>
void HttpConnection<Stream>::SendText(bhttp::status status, const Request* request, std::string text) {
  bhttp::response<bhttp::string_body> response{status, request ? request->version() : 11};
  response.set(bhttp::field::content_type, "text/plain; charset=utf-8");
  response.body() = std::move(text) + "\n";
  response.keep_alive(request != nullptr && request->keep_alive());
  response.prepare_payload();
  if (request != nullptr && request->method() == bhttp::verb::head) response.body().clear();
  Send(std::move(response));
}

template <class Stream>
void HttpConnection<Stream>::Shutdown() {
  if (upgraded_) return;
  beast::error_code ignored;
  auto& socket = beast::get_lowest_layer(stream_).socket();
  socket.shutdown(tcp::socket::shutdown_send, ignored);
  beast::get_lowest_layer(stream_).cancel();
}

namespace {

using TlsStream = beast::ssl_stream<beast::tcp_stream>;

// A connection on a TLS port: a TLS client is served over TLS; a plain-text one is told in plain text.
class TlsDetector : public std::enable_shared_from_this<TlsDetector> {
 public:
  TlsDetector(tcp::socket socket, std::shared_ptr<const HttpOptions> options,
              std::shared_ptr<HttpListener::Connections> connections)
      : stream_(std::move(socket)), options_(std::move(options)), connections_(std::move(connections)) {}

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
                                                                       self->options_, self->connections_)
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
};

}  // namespace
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
    if (options->tls) {
      std::make_shared<internal::TlsDetector>(std::move(socket), options, connections)->Start();
    } else {
      std::make_shared<internal::HttpConnection<beast::tcp_stream>>(beast::tcp_stream(std::move(socket)),
                                                                    beast::flat_buffer(), options, connections)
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
