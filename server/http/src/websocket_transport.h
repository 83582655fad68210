// A WebSocket connection as a Session's transport (ts/net/session_transport.h): each binary message
// read is one Envelope, given to the session framed (a 4-byte length, then the message) as the TCP
// stream would carry it; each frame the session writes goes out as one binary message. A text
// message, or one over max_message_bytes, is refused through ReadDone's `refused` (the session
// answers it as a framing error); the client's close frame reads as the end of the stream. Close
// sends a close frame when no write is in flight, bounded by kCloseTimeout, else drops the TCP
// connection at once.
//
// Internal to ts::http. Thread-safety: on the connection's strand only. Lifetime: shared; pending
// operations hold it.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "beast.h"
#include "ts/net/session_transport.h"
#include "ts/proto/framing.h"

namespace ts::http::internal {

inline constexpr std::chrono::seconds kWebSocketHandshakeTimeout{10};

template <class Next>  // boost::beast::tcp_stream, or beast::ssl_stream of one
class WebSocketTransport final : public net::SessionTransport,
                                 public std::enable_shared_from_this<WebSocketTransport<Next>> {
 public:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;
  using Ready = std::function<void(std::shared_ptr<net::SessionTransport>)>;

  WebSocketTransport(Next next, std::size_t max_message_bytes) : ws_(std::move(next)), max_(max_message_bytes) {}

  // Answers the upgrade `request`; `ready` gets the transport once the handshake succeeded (a failed
  // one closes the connection: the client's WebSocket reports it).
  void Accept(Request request, Ready ready) {
    namespace websocket = boost::beast::websocket;
    boost::beast::get_lowest_layer(ws_).expires_never();  // the websocket's own timeouts from here
    ws_.set_option(websocket::stream_base::timeout{kWebSocketHandshakeTimeout, websocket::stream_base::none(), false});
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
      response.set(boost::beast::http::field::server, "tunnelsight-server");
    }));
    ws_.read_message_max(0);   // the limit is ours, answered with an error reply (OnRead)
    ws_.auto_fragment(false);  // a keyframe goes out as one frame, its shared parts not copied
    ws_.binary(true);
    auto held = std::make_shared<Request>(std::move(request));
    ws_.async_accept(
        *held, [self = this->shared_from_this(), held, ready = std::move(ready)](const boost::system::error_code& ec) {
          if (ec) {
            self->Teardown();
            return;
          }
          ready(self);
        });
  }

  boost::asio::ip::tcp::socket& socket() override { return boost::beast::get_lowest_layer(ws_).socket(); }
  void AsyncHandshake(WriteDone done) override {
    boost::asio::post(socket().get_executor(), [done = std::move(done)] { done(boost::system::error_code()); });
  }

  void AsyncRead(ReadDone done) override {
    if (!in_message_) {
      // A fresh message: 4 bytes kept in front for its length, written once it is whole.
      if (buffer_.capacity() > kKeepBufferBytes) buffer_ = boost::beast::flat_buffer();
      buffer_.consume(buffer_.size());
      buffer_.commit(boost::asio::buffer_copy(buffer_.prepare(proto::kFrameHeaderBytes),
                                              boost::asio::buffer("\0\0\0\0", proto::kFrameHeaderBytes)));
    }
    ws_.async_read_some(buffer_.prepare(kReadChunkBytes),
                        [self = this->shared_from_this(), done = std::move(done)](
                            const boost::system::error_code& ec, std::size_t n) { self->OnRead(ec, n, done); });
  }

  std::size_t buffered_bytes() const override { return in_message_ ? buffer_.size() - proto::kFrameHeaderBytes : 0; }

  void AsyncWrite(const std::vector<boost::asio::const_buffer>& buffers, WriteDone done) override {
    SplitFrames(buffers);
    writing_ = true;
    WriteMessage(0, std::move(done));
  }

  void Close() override {
    if (closed_) return;
    closed_ = true;
    if (writing_ || !ws_.is_open()) {
      Teardown();
      return;
    }
    ws_.async_close(boost::beast::websocket::close_code::normal,
                    [self = this->shared_from_this()](const boost::system::error_code&) { self->Teardown(); });
  }

 private:
  static constexpr std::size_t kReadChunkBytes = 64 * 1024;
  static constexpr std::size_t kKeepBufferBytes = 1024 * 1024;  // a bigger message's buffer is let go of

  void OnRead(const boost::system::error_code& ec, std::size_t n, const ReadDone& done) {
    namespace websocket = boost::beast::websocket;
    buffer_.commit(n);
    if (ec == websocket::error::closed) {
      done(boost::asio::error::eof, {}, Status::Ok());
      return;
    }
    if (ec) {
      done(ec, {}, Status::Ok());
      return;
    }
    const std::size_t payload = buffer_.size() - proto::kFrameHeaderBytes;
    if (ws_.got_text() || payload > max_) {
      in_message_ = false;
      buffer_ = boost::beast::flat_buffer();
      done({}, {},
           ws_.got_text()
               ? Status::InvalidArgument(
                     "framing error: a WebSocket text message: this server takes binary messages, each "
                     "one serialized tunnelsight.v1.Envelope")
               : Status::ResourceExhausted("framing error: a WebSocket message of more than " + std::to_string(max_) +
                                           " bytes exceeds the limit of " + std::to_string(max_) + " bytes"));
      return;
    }
    in_message_ = !ws_.is_message_done();
    if (in_message_) {
      done({}, {}, Status::Ok());
      return;
    }
    const std::string header = proto::EncodeLength(payload);
    auto* bytes = static_cast<char*>(buffer_.data().data());
    std::copy(header.begin(), header.end(), bytes);
    done({}, std::string_view(bytes, buffer_.size()), Status::Ok());
  }

  // The frames in `buffers` (each a 4-byte length, then its bytes, possibly across buffers) as one
  // list of buffers per message, the lengths left out.
  void SplitFrames(const std::vector<boost::asio::const_buffer>& buffers) {
    messages_.clear();
    unsigned char header[proto::kFrameHeaderBytes] = {};
    std::size_t header_fill = 0;
    std::size_t remaining = 0;
    for (const auto& buffer : buffers) {
      const auto* p = static_cast<const unsigned char*>(buffer.data());
      std::size_t n = buffer.size();
      while (n > 0) {
        if (remaining == 0) {
          header[header_fill++] = *p++;
          --n;
          if (header_fill < proto::kFrameHeaderBytes) continue;
          header_fill = 0;
          remaining = (std::size_t{header[0]} << 24) | (std::size_t{header[1]} << 16) | (std::size_t{header[2]} << 8) |
                      std::size_t{header[3]};
          messages_.emplace_back();
          continue;
        }
        const std::size_t take = std::min(remaining, n);
        messages_.back().push_back(boost::asio::const_buffer(p, take));
        p += take;
        n -= take;
        remaining -= take;
      }
    }
  }

  void WriteMessage(std::size_t i, WriteDone done) {
    if (i == messages_.size()) {
      writing_ = false;
      done({});
      return;
    }
    ws_.async_write(messages_[i], [self = this->shared_from_this(), i, done = std::move(done)](
                                      const boost::system::error_code& ec, std::size_t) mutable {
      if (ec) {
        self->writing_ = false;
        done(ec);
        return;
      }
      self->WriteMessage(i + 1, std::move(done));
    });
  }

  void Teardown() {
    boost::system::error_code ignored;
    socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
    socket().close(ignored);
  }

  boost::beast::websocket::stream<Next> ws_;
  const std::size_t max_;
  boost::beast::flat_buffer buffer_;  // the message being read, after 4 bytes kept for its length
  bool in_message_ = false;
  std::vector<std::vector<boost::asio::const_buffer>> messages_;  // the write in flight, per message
  bool writing_ = false;
  bool closed_ = false;
};

}  // namespace ts::http::internal
