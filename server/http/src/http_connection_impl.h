// The member functions of HttpConnection (http_connection.h), included by the two files that
// instantiate it, one per stream type (http_connection_plain.cpp, http_connection_tls.cpp): Beast's
// HTTP and WebSocket templates over TLS are the heaviest code of the tree to compile, and two files
// build side by side. Internal to ts::http.
#pragma once

#include <algorithm>
#include <cctype>
#include <chrono>
#include <string>
#include <utility>

#include "beast.h"
#include "http_connection.h"
#include "ts/http/static_files.h"
#include "websocket_transport.h"

namespace ts::http::internal {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using tcp = asio::ip::tcp;

inline constexpr std::chrono::seconds kRequestTimeout{30};
inline constexpr std::chrono::seconds kWriteTimeout{60};
inline constexpr std::uint32_t kMaxHeaderBytes = 16 * 1024;
inline constexpr std::uint64_t kMaxBodyBytes = 64 * 1024;
inline constexpr const char* kServerName = "tunnelsight-server";

inline std::string_view View(boost::beast::string_view text) { return {text.data(), text.size()}; }
inline std::string_view PathOf(boost::beast::string_view target) {
  return View(target).substr(0, View(target).find_first_of("?#"));
}

// Whether a WebSocket upgrade comes from this server's own page, or from no browser page at all (no
// Origin): a page of another site that a user has open must not reach the server through the user's
// browser (cross-site WebSocket hijacking). A proxy must pass Host on (docs/web-serving.md).
inline bool SameOrigin(std::string_view origin, std::string_view host) {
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

inline bhttp::status StatusOf(const Status& status) {
  switch (status.code()) {
    case StatusCode::kNotFound:
      return bhttp::status::not_found;
    case StatusCode::kPermissionDenied:
      return bhttp::status::forbidden;
    default:
      return bhttp::status::bad_request;
  }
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

}  // namespace ts::http::internal
