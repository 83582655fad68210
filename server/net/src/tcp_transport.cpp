// The TCP transport of a Session (ts/net/session_transport.h): the framed byte stream as it is, over
// plain TCP or TLS (ts/transport/any_stream.h).
#include <memory>

#include "ts/net/session_transport.h"
#include "ts/transport/any_stream.h"

namespace ts::net {
namespace {

namespace asio = boost::asio;

class TcpTransport final : public SessionTransport, public std::enable_shared_from_this<TcpTransport> {
 public:
  TcpTransport(asio::ip::tcp::socket socket, const std::shared_ptr<asio::ssl::context>& tls)
      : stream_(tls ? transport::AnyStream(std::move(socket), *tls) : transport::AnyStream(std::move(socket))) {}

  asio::ip::tcp::socket& socket() override { return stream_.socket(); }
  bool tls_pending() const override { return tls_ && !handshaken_; }
  bool raw_socket() const override { return !tls_; }
  void AsyncHandshake(WriteDone done) override {
    stream_.AsyncHandshake(transport::AnyStream::Side::server,
                           [self = shared_from_this(), done = std::move(done)](const boost::system::error_code& ec) {
                             self->handshaken_ = !ec;
                             done(ec);
                           });
  }
  void AsyncRead(ReadDone done) override {
    stream_.AsyncReadSome(
        asio::buffer(buffer_.get(), kReadBufferBytes),
        [self = shared_from_this(), done = std::move(done)](const boost::system::error_code& ec, std::size_t n) {
          done(ec, std::string_view(self->buffer_.get(), n), Status::Ok());
        });
  }
  void AsyncWrite(const std::vector<asio::const_buffer>& buffers, WriteDone done) override {
    stream_.AsyncWrite(buffers, [self = shared_from_this(), done = std::move(done)](const boost::system::error_code& ec,
                                                                                    std::size_t) { done(ec); });
  }
  void Close() override { stream_.Close(); }

 private:
  transport::AnyStream stream_;
  const bool tls_ = stream_.tls();
  bool handshaken_ = false;
  // Not zero-filled: an idle connection then holds only the pages its reads touched (a thousand
  // idle connections cost ~68 KiB each with a zeroed array).
  static constexpr std::size_t kReadBufferBytes = 64 * 1024;
  std::unique_ptr<char[]> buffer_ = std::make_unique_for_overwrite<char[]>(kReadBufferBytes);
};

}  // namespace

std::shared_ptr<SessionTransport> MakeTcpTransport(asio::ip::tcp::socket socket,
                                                   const std::shared_ptr<asio::ssl::context>& tls) {
  return std::make_shared<TcpTransport>(std::move(socket), tls);
}

}  // namespace ts::net
