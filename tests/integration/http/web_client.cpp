#include "web_client.h"

// clang-format off
#include <utility>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
// clang-format on
#include <variant>

namespace ts::testing {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
namespace websocket = boost::beast::websocket;
using tcp = asio::ip::tcp;

constexpr std::chrono::seconds kTimeout{5};

// Runs `io` until `done` or `timeout`; on a timeout, `cancel` stops what is pending. Whether it finished.
template <class Cancel>
bool RunUntil(asio::io_context& io, const bool& done, std::chrono::milliseconds timeout, Cancel cancel) {
  io.restart();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done && std::chrono::steady_clock::now() < deadline) {
    if (io.run_one_until(deadline) == 0) break;
  }
  if (done) return true;
  cancel();
  io.restart();
  io.run();
  return false;
}

}  // namespace

struct WebSocketClient::Impl {
  asio::io_context io;
  asio::ssl::context tls{asio::ssl::context::tls_client};
  std::variant<websocket::stream<beast::tcp_stream>, websocket::stream<beast::ssl_stream<beast::tcp_stream>>> ws;
  beast::flat_buffer buffer;

  explicit Impl(bool use_tls)
      : ws(use_tls ? decltype(ws)(std::in_place_index<1>, io, tls) : decltype(ws)(std::in_place_index<0>, io)) {}

  tcp::socket& socket() {
    return std::visit([](auto& s) -> tcp::socket& { return beast::get_lowest_layer(s).socket(); }, ws);
  }
  void Cancel() {
    beast::error_code ignored;
    socket().close(ignored);
  }
  template <class Start>
  beast::error_code Run(Start start, std::chrono::milliseconds timeout = kTimeout) {
    bool done = false;
    beast::error_code result;
    std::visit(
        [&](auto& s) {
          start(s, [&](beast::error_code ec, auto&&...) {
            result = ec;
            done = true;
          });
        },
        ws);
    if (!RunUntil(io, done, timeout, [this] { Cancel(); })) return asio::error::timed_out;
    return result;
  }
};

WebSocketClient::WebSocketClient(std::uint16_t port, std::string ca_file, std::string target, std::string origin)
    : impl_(std::make_unique<Impl>(!ca_file.empty())) {
  beast::error_code ec;
  if (!ca_file.empty()) impl_->tls.load_verify_file(ca_file, ec);
  if (!ec) impl_->socket().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), ec);
  if (!ec && !ca_file.empty()) {
    auto& tls = std::get<1>(impl_->ws).next_layer();
    tls.set_verify_mode(asio::ssl::verify_peer);
    ec = impl_->Run([&](auto&, auto done) { tls.async_handshake(asio::ssl::stream_base::client, done); });
  }
  if (!ec) {
    ec = impl_->Run([&](auto& s, auto done) {
      s.binary(true);
      if (!origin.empty()) {
        s.set_option(websocket::stream_base::decorator(
            [origin](websocket::request_type& request) { request.set(bhttp::field::origin, origin); }));
      }
      s.async_handshake("127.0.0.1:" + std::to_string(port), target, done);
    });
  }
  connected_ = !ec;
  if (ec) error_ = ec.message();
}

WebSocketClient::~WebSocketClient() = default;

bool WebSocketClient::Send(const v1::Envelope& envelope) { return SendBinary(envelope.SerializeAsString()); }

bool WebSocketClient::SendBinary(const std::string& bytes) {
  return !impl_->Run([&](auto& s, auto done) {
    s.binary(true);
    s.async_write(asio::buffer(bytes), done);
  });
}

bool WebSocketClient::SendText(const std::string& text) {
  return !impl_->Run([&](auto& s, auto done) {
    s.text(true);
    s.async_write(asio::buffer(text), done);
  });
}

std::optional<v1::Envelope> WebSocketClient::Greet(const std::string& token) {
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(1);
  hello.mutable_hello()->set_client_name("web-test");
  hello.mutable_hello()->set_token(token);
  if (!Send(hello)) return std::nullopt;
  return Receive();
}

std::optional<v1::Envelope> WebSocketClient::Receive(std::chrono::milliseconds timeout) {
  impl_->buffer.clear();
  if (impl_->Run([&](auto& s, auto done) { s.async_read(impl_->buffer, done); }, timeout)) return std::nullopt;
  v1::Envelope message;
  const auto data = impl_->buffer.cdata();
  if (!message.ParseFromArray(data.data(), static_cast<int>(data.size()))) return std::nullopt;
  return message;
}

bool WebSocketClient::Closed(std::chrono::milliseconds timeout) {
  for (;;) {
    impl_->buffer.clear();
    const auto ec = impl_->Run([&](auto& s, auto done) { s.async_read(impl_->buffer, done); }, timeout);
    if (ec == asio::error::timed_out) return false;
    if (ec) return true;  // websocket::error::closed, or the end of the stream
  }
}

HttpReply HttpRequest(std::uint16_t port, const std::string& method, const std::string& target) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  HttpReply reply;
  beast::error_code ec;
  stream.socket().connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), ec);
  if (ec) return reply;
  bhttp::request<bhttp::string_body> request{bhttp::string_to_verb(method), target, 11};
  request.set(bhttp::field::host, "127.0.0.1");
  request.set(bhttp::field::connection, "close");
  if (method == "POST") request.body() = "x";
  request.prepare_payload();
  bhttp::response_parser<bhttp::string_body> parser;
  parser.skip(method == "HEAD");
  beast::flat_buffer buffer;
  bool done = false;
  bhttp::async_write(stream, request, [&](beast::error_code write_ec, std::size_t) {
    if (write_ec) {
      done = true;
      return;
    }
    bhttp::async_read(stream, buffer, parser, [&](beast::error_code read_ec, std::size_t) {
      ec = read_ec;
      done = true;
    });
  });
  if (!RunUntil(io, done, kTimeout, [&] { stream.close(); }) || ec) return reply;
  const auto& response = parser.get();
  auto field = [&](bhttp::field f) {
    const auto v = response[f];
    return std::string(v.data(), v.size());
  };
  reply.status = static_cast<int>(response.result_int());
  reply.content_type = field(bhttp::field::content_type);
  reply.cache_control = field(bhttp::field::cache_control);
  reply.content_length = field(bhttp::field::content_length);
  reply.body = response.body();
  return reply;
}

}  // namespace ts::testing
