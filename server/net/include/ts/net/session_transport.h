// How a Session's bytes travel: the seam between the session's logic (the Hello, tokens, roles,
// limits, requests and pushes of ts/net/session.h) and the transport under it, so that one session
// logic serves two transports. The session speaks the framed byte stream of proto/README.md (a 4-byte
// length, then an Envelope) both ways; a transport carries it as it is (TCP, plain or TLS:
// MakeTcpTransport) or converts it (WebSocket, one binary message per Envelope: ts/http).
//
// Thread-safety: used on one strand, the executor of socket(). Lifetime: held by shared_ptr; its
// pending operations hold it (never the session), so a transport may outlive its session briefly.
// Failure: through each operation's error_code or `refused`; nothing throws.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "ts/net/asio.h"
// clang-format off
#include <boost/asio/ssl/context.hpp>
// clang-format on
#include "ts/status.h"

namespace ts::net {

class SessionTransport {
 public:
  // `framed`: bytes of the framed stream for the session's decoder, valid until the next read (empty
  // while a WebSocket message arrives in parts); `refused`: not OK when what came breaks the
  // transport's own rules (a WebSocket text message, or one over the size limit), named for the
  // client's error reply. Asio's eof: the client has said all it will.
  using ReadDone = std::function<void(const boost::system::error_code& ec, std::string_view framed, Status refused)>;
  using WriteDone = std::function<void(const boost::system::error_code& ec)>;

  virtual ~SessionTransport() = default;

  // The TCP socket underneath: endpoints, options, readiness waits and peeks (never its bytes, except
  // on a plain TCP transport).
  virtual boost::asio::ip::tcp::socket& socket() = 0;
  // A TLS handshake comes before any message (a TCP transport with TLS): the session peeks at the
  // first byte, then calls AsyncHandshake. False when TLS, if any, is done already.
  virtual bool tls_pending() const { return false; }
  virtual void AsyncHandshake(WriteDone done) = 0;
  // Whether pushes may go out through a second descriptor of socket() (plain TCP only).
  virtual bool raw_socket() const { return false; }

  // Reads what comes next; one read at a time.
  virtual void AsyncRead(ReadDone done) = 0;
  // Bytes of an unfinished message the transport holds itself (not yet given as `framed`), charged
  // by the session to its inbound budget like the decoder's.
  virtual std::size_t buffered_bytes() const { return 0; }
  // Writes all of `buffers`, which hold whole frames (a frame may span several buffers); one write
  // at a time. The buffers stay valid until `done`.
  virtual void AsyncWrite(const std::vector<boost::asio::const_buffer>& buffers, WriteDone done) = 0;
  // Ends the connection: pending operations complete with errors. A WebSocket transport with no
  // write in flight says goodbye first (a close frame, bounded in time).
  virtual void Close() = 0;
};

// Plain TCP, or TLS when `tls` is set (ts/transport/any_stream.h).
std::shared_ptr<SessionTransport> MakeTcpTransport(boost::asio::ip::tcp::socket socket,
                                                   const std::shared_ptr<boost::asio::ssl::context>& tls);

}  // namespace ts::net
