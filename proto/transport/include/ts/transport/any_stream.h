// One byte stream over TCP, plain or TLS (Boost.Asio SSL over OpenSSL), chosen when the connection
// is made, so that the server's sessions and the client's connection are written once for both.
// The TLS handshake is the first operation on a TLS stream; on a plain one it completes at once.
//
// Thread-safety: as the underlying socket (one strand or thread at a time). Ownership: owns the
// socket. Failure: every operation reports through its handler's error_code; nothing throws.
#pragma once

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <cstddef>
#include <utility>
#include <variant>

namespace ts::transport {

// A completion condition for boost::asio::async_write that writes everything with up to
// kMaxWriteBytes per system call rather than Asio's default 64 KiB: a 400 KB keyframe then goes into
// the socket in one call when there is room, instead of seven calls each completed through the
// connection's strand, which cost the server context switches and throughput
// (docs/bench/server-throughput.md). Larger calls hold a thread longer: 1 MiB measured best.
inline constexpr std::size_t kMaxWriteBytes = 1024 * 1024;
inline auto LargeWrites() {
  return [](const boost::system::error_code& ec, std::size_t) -> std::size_t { return ec ? 0 : kMaxWriteBytes; };
}

class AnyStream {
 public:
  using Socket = boost::asio::ip::tcp::socket;
  using TlsStream = boost::asio::ssl::stream<Socket>;
  using Side = boost::asio::ssl::stream_base::handshake_type;

  explicit AnyStream(Socket socket) : stream_(std::in_place_type<Socket>, std::move(socket)) {}
  AnyStream(Socket socket, boost::asio::ssl::context& tls)
      : stream_(std::in_place_type<TlsStream>, std::move(socket), tls) {}

  bool tls() const { return std::holds_alternative<TlsStream>(stream_); }
  // The TCP socket underneath (options, endpoints, close).
  Socket& socket() {
    if (auto* s = std::get_if<TlsStream>(&stream_)) return s->next_layer();
    return std::get<Socket>(stream_);
  }
  Socket::executor_type get_executor() { return socket().get_executor(); }
  // The TLS stream, for its settings (server name, peer verification); null when plain.
  TlsStream* tls_stream() { return std::get_if<TlsStream>(&stream_); }

  template <typename Handler>
  void AsyncHandshake(Side side, Handler&& handler) {
    if (auto* s = std::get_if<TlsStream>(&stream_)) {
      s->async_handshake(side, std::forward<Handler>(handler));
    } else {
      boost::asio::post(get_executor(), [h = std::forward<Handler>(handler)]() mutable { h(boost::system::error_code()); });
    }
  }
  template <typename Buffers, typename Handler>
  void AsyncReadSome(const Buffers& buffers, Handler&& handler) {
    std::visit([&](auto& s) { s.async_read_some(buffers, std::forward<Handler>(handler)); }, stream_);
  }
  // All of `buffers`, as boost::asio::async_write, in system calls of up to kMaxWriteBytes each.
  template <typename Buffers, typename Handler>
  void AsyncWrite(const Buffers& buffers, Handler&& handler) {
    std::visit([&](auto& s) { boost::asio::async_write(s, buffers, LargeWrites(), std::forward<Handler>(handler)); },
               stream_);
  }

  // Shuts the TCP connection down both ways and closes it (a TLS close_notify is not waited for:
  // the protocol's own messages say when a conversation ends).
  void Close() {
    boost::system::error_code ignored;
    socket().shutdown(Socket::shutdown_both, ignored);
    socket().close(ignored);
  }

 private:
  std::variant<Socket, TlsStream> stream_;
};

}  // namespace ts::transport
