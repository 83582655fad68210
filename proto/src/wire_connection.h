// A client's connection to tunnelsight-server, internal to ts_client: TCP connect (and the TLS
// handshake, when asked for), the Hello handshake (with the token), then a reader thread that
// decodes every frame. Replies are matched to their requests by id, so calls from several threads
// may be in flight at once; pushes (request id 0, not errors) go to a handler on the reader
// thread, stamped with their arrival time.
//
// Thread-safety: Call, Send and the accessors may be used from any thread. The push handler runs
// on the reader thread and must not call Call (it would wait for itself).
// Failure: a broken connection (the server closed it, an I/O or framing error, or an ErrorReply
// with id 0 about the stream) fails every waiting call and every later one with its Status; a call
// that times out fails alone (its late reply is dropped) and the connection stays usable.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "asio.h"
#include "ts/client/tls_options.h"
#include "ts/mutex.h"
#include "ts/proto/framing.h"
#include "ts/status.h"
#include "ts/transport/any_stream.h"
#include "tunnelsight.pb.h"

namespace ts::client::internal {

namespace v1 = ::tunnelsight::v1;
using Clock = std::chrono::steady_clock;

// Runs `body`, turning an escaping exception (bad_alloc, an Asio or protobuf throw) into a Status:
// no exception leaves the client library.
template <typename F>
auto Guarded(F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::exception& e) {
    return Status::Internal(std::string("client library error: ") + e.what());
  }
}

struct WireOptions {
  std::string client_name = "tunnelsight-client";
  std::string token;                                 // Hello.token; "" for none
  std::chrono::milliseconds connect_timeout{5'000};  // resolve, connect and handshake together
  std::size_t max_message_bytes = proto::kMaxMessageBytes;
  TlsOptions tls;
};

struct WireReply {
  v1::Envelope envelope;
  Clock::time_point received;  // when the reader decoded it
};

// `reply` to a request of kind `request_kind` ("probe", ...) as its caller takes it: an ErrorReply
// is its Status (code, message, field), a reply of another body than `expected` kInternal.
Result<v1::Envelope> CheckReply(std::string_view request_kind, v1::Envelope reply, v1::Envelope::BodyCase expected);
Result<v1::Envelope> CheckReply(const v1::Envelope& request, v1::Envelope reply, v1::Envelope::BodyCase expected);

class WireConnection {
 public:
  // A push: the message, when it arrived, and its size on the wire (frame header included).
  using PushHandler = std::function<void(v1::Envelope message, Clock::time_point received, std::size_t frame_bytes)>;

  // Connects to host:port and does the handshake. kUnavailable when the server cannot be reached
  // or does not answer in time; the server's error (a refused token, another protocol version) as
  // its Status.
  static Result<std::unique_ptr<WireConnection>> Open(const std::string& host, std::uint16_t port,
                                                      const WireOptions& options, PushHandler on_push);
  ~WireConnection();
  WireConnection(const WireConnection&) = delete;
  WireConnection& operator=(const WireConnection&) = delete;

  // Sends `request` under a fresh id and waits at most `timeout` for its reply. An ErrorReply is its
  // Status; a reply of another body than `expected` is kInternal.
  Result<WireReply> Call(v1::Envelope request, v1::Envelope::BodyCase expected, std::chrono::milliseconds timeout);

  // HelloReply's fields.
  const std::string& server_version() const { return server_version_; }
  const std::string& role() const { return role_; }
  // Every byte read from the socket so far.
  std::uint64_t bytes_received() const { return bytes_received_.load(); }
  // OK while usable, else why not.
  Status broken() const;
  // Closes the socket and joins the reader; later calls fail. Idempotent.
  void Close();

 private:
  explicit WireConnection(PushHandler on_push, std::size_t max_message_bytes);
  Status Connect(const std::string& host, std::uint16_t port, const TlsOptions& tls, Clock::time_point deadline);
  void StartReading();
  void ReadMore();
  void OnMessage(v1::Envelope message, Clock::time_point received);
  void Break(Status why);
  void QueueWrite(std::string frame);
  void WriteNext();

  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;  // while connecting; then moved into stream_
  std::shared_ptr<boost::asio::ssl::context> tls_context_;  // outlives stream_
  std::optional<transport::AnyStream> stream_;            // once connected
  std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work_;
  std::thread reader_;
  PushHandler on_push_;
  proto::FrameDecoder decoder_;                // on the reader thread
  std::array<char, 64 * 1024> read_buffer_{};  // on the reader thread
  std::deque<std::string> writes_;             // on the reader thread: frames to send, front in flight
  std::atomic<std::uint64_t> bytes_received_{0};

  mutable ts::Mutex mu_;
  ts::CondVar replied_;
  std::uint64_t next_id_ GUARDED_BY(mu_) = 1;
  std::map<std::uint64_t, std::optional<Result<WireReply>>> waiting_ GUARDED_BY(mu_);
  Status broken_ GUARDED_BY(mu_);
  bool closed_ GUARDED_BY(mu_) = false;

  std::string server_version_, role_;
};

}  // namespace ts::client::internal
