// One client connection, shaped like Beast's advanced_server session: all of its state lives on its
// own strand (the socket's executor), at most one write is in flight, and the send queue is bounded:
// replies still being computed count against it, and reading pauses while it is full.
//
// Transport: plain TCP, or TLS when SessionOptions::tls is set (transport/any_stream.h), or any
// SessionTransport (ts/net/session_transport.h: a WebSocket, one message per Envelope, from ts/http).
// The session always speaks the framed stream; what a transport refuses (a WebSocket text message)
// is answered as a framing error.
// Protocol: the first message must be Hello of kProtocolVersion, answered here with HelloReply (or
// an ErrorReply naming both versions, then close). Its token goes to SessionOptions::authenticate:
// a refused token gets an ErrorReply (PERMISSION_DENIED, field "token") and a close; otherwise the
// HelloReply names the role and the HandlerFactory makes the connection's handler, which gets every
// later request and may push messages (ts/net/connection.h). Replies are framed and queued ahead of
// pushes; pushes wait under their replace key (one unsent per key). Client mistakes get an
// ErrorReply, never a silent disconnect: a framing error, a stream that ends inside a message, or a
// missing Hello is answered, then the connection closes. Timeouts: no Hello within handshake_timeout, or nothing sent,
// received or computed for idle_timeout, gets an ErrorReply and a close; a close waits at most close_grace for
// in-flight replies, and drops unsent pushes at once (streams stop, replies finish); once closed for
// good the handler is told Abandoned(), so that work nobody will read is dropped. Pushes may be
// written by the threads of SessionOptions::bulk_io, replies always by the network threads.
//
// Limits (each refusal is an ErrorReply naming the limit and its server flag; proto/README.md
// "Timeouts and flow control"): a message must arrive whole within message_timeout of its first
// byte; bytes of unfinished messages beyond the first kFreeInboundBytes of each connection are
// charged to inbound_budget, and a connection that would pass it is refused and closed; every
// string of a request is at most max_string_bytes (else an error naming the field, the connection
// stays usable); replies queued for the client are at most max_queued_bytes per connection and
// charged to outbound_budget: a reply that would pass either is replaced by an ErrorReply
// (RESOURCE_EXHAUSTED) and reading pauses while the connection is at its own limit; a connection
// beyond max_connections is told so and closed; a connection of role none is closed
// unauthenticated_timeout after its Hello. Error texts sent and logged are cut to
// kMaxEchoedBytes. What a closed connection queued is released at the close.
//
// Writes: one in flight per connection, on one of two lanes: the network lane (the strand, through
// the socket) or the bulk lane (a strand of bulk_io, through the second descriptor). A write's
// completion books the next one on its own lane, so a stream of keyframes on the bulk lane never
// crosses to the network threads; the lanes hand over only when what comes next belongs to the
// other one (a reply, a prompt push). The write queues are therefore guarded by a mutex
// (write_mu_), never held while calling out.
//
// Code: the handshake, reads, dispatch, timers and the close are session.cpp; the write path (reply
// queueing, flow control, pushes, the write loop) is session_writer.cpp. One class: both halves
// share the strand, the socket and the lifetime that every pending operation holds.
//
// Thread-safety: Start, Drain and Stop may be called from any thread; the write path runs on either
// lane's strand under write_mu_; the rest runs on the strand.
// Lifetime: held by shared_ptr; every pending operation and every outstanding `done` callback keeps
// the session alive (a PushChannel does not). The io_context must outlive every `done` call (join
// the workers first).
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ts/auth/token_table.h"
#include "ts/mutex.h"
#include "ts/net/asio.h"
#include "ts/net/byte_budget.h"
#include "ts/net/connection.h"
#include "ts/net/request_log.h"
#include "ts/net/session_transport.h"
#include "ts/proto/envelope.h"
#include "ts/proto/framing.h"
#include "ts/transport/any_stream.h"

namespace ts::net {

namespace v1 = ::tunnelsight::v1;

struct SessionOptions {
  std::string server_version = "tunnelsight-server";
  std::chrono::milliseconds handshake_timeout{5'000};
  std::chrono::milliseconds idle_timeout{300'000};
  std::chrono::milliseconds close_grace{5'000};
  // Replies queued or being computed, at most; reading pauses at the limit.
  std::size_t send_queue_limit = 16;
  std::size_t max_message_bytes = proto::kMaxMessageBytes;
  // A message must arrive whole within this once its first byte has (a trickle does not hold a
  // connection and its buffer for ever); time spent with reading paused by the server is not counted.
  std::chrono::milliseconds message_timeout{30'000};
  // A connection whose Hello got role none (no token on a --require-read-token server) is closed
  // this long after its Hello, active or not: it may do nothing, so it holds no slot for long.
  std::chrono::milliseconds unauthenticated_timeout{10'000};
  // Every string field of a request (names, ids, paths; not `bytes` fields), at most.
  std::size_t max_string_bytes = 1024;
  // Bytes of replies queued for one connection (framed, not yet written), at most.
  std::size_t max_queued_bytes = std::size_t{128} << 20;
  // Server-wide budgets (ts/net/byte_budget.h), shared by every session; null: unbounded.
  std::shared_ptr<ByteBudget> inbound_budget;   // unfinished messages
  std::shared_ptr<ByteBudget> outbound_budget;  // queued replies
  // Connections served at once, at most (0: no limit); beyond it a connection gets an ErrorReply
  // (UNAVAILABLE) naming the limit, then the close.
  std::size_t max_connections = 0;
  LogSink log;  // empty: no request log
  // Told every request the log records (set or not), e.g. for metrics (ts/metrics/registry.h); on any
  // thread, once per entry: fast and thread-safe. Empty: nobody is told.
  std::function<void(const RequestLogEntry& entry)> observe;
  // Checks Hello.token ("" when the client sent none) and says what it grants; an error refuses
  // the connection (its message is sent). Called on a network thread: fast and thread-safe.
  // Empty: no token is checked and every connection gets role read.
  // (auth::AccessPolicy::Authenticate is such a check.)
  std::function<Result<auth::Grant>(std::string_view token)> authenticate;
  // Set (plain TCP only): a write that carries only a push (a streaming keyframe, no reply) goes out
  // on the thread(s) of the io_context this gives the session (called once per session, on a
  // network thread), through a second descriptor of the same socket, so that the network threads
  // stay free for reads and replies: under load a query's or a seek's answer then waits for a
  // network thread that is not busy copying megabytes (docs/bench/server-throughput.md). One write
  // is in flight per connection either way, so the bytes never interleave. What it gives must
  // outlive every session. Empty: the network threads write everything.
  std::function<boost::asio::io_context*()> bulk_io;
  // Set: every connection speaks TLS (the handshake counts against handshake_timeout); a client
  // that starts in plain text gets a plain ErrorReply saying so, then the close. Null: plain TCP.
  std::shared_ptr<boost::asio::ssl::context> tls;
};

class ConnectionRegistry;

class Session : public std::enable_shared_from_this<Session> {
 public:
  // `socket` is connected and its executor is a strand. `registry` tracks the session until closed.
  // A TCP session: plain, or TLS when options->tls is set.
  Session(boost::asio::ip::tcp::socket socket, HandlerFactory factory, std::shared_ptr<const SessionOptions> options,
          std::shared_ptr<ConnectionRegistry> registry);
  // A session over any transport (a WebSocket: ts/http), whose socket's executor is a strand.
  Session(std::shared_ptr<SessionTransport> transport, HandlerFactory factory,
          std::shared_ptr<const SessionOptions> options, std::shared_ptr<ConnectionRegistry> registry);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Registers with the registry and starts reading. Call once.
  void Start();
  // Stops reading, lets in-flight replies finish (at most close_grace), then closes.
  void Drain();
  // Closes now; replies still being computed are dropped when they arrive.
  void Stop();
  // Checks the Hello's token again with SessionOptions::authenticate (the server reread its tokens
  // file): a token no longer valid, or now granting less than the connection's role, gets an
  // ErrorReply (PERMISSION_DENIED, field "token") and the close; otherwise nothing changes.
  void Reauthenticate();

  // "127.0.0.1:50312".
  const std::string& peer() const { return peer_; }

  // Bytes of an unfinished message each connection may hold without charging inbound_budget (one
  // read's worth: small requests never wait on the budget).
  static constexpr std::size_t kFreeInboundBytes = 64 * 1024;
  // Error messages sent and logged are cut to this many bytes (with a note of the full size).
  static constexpr std::size_t kMaxEchoedBytes = 1024;

 private:
  enum class Phase { kAwaitingHello, kReady, kClosing, kClosed };
  enum class Lane { kNetwork, kBulk };
  class Channel;
  struct PendingPush {
    std::string key;
    std::string head;
    std::vector<SharedBytes> parts;
    PushLane lane = PushLane::kPrompt;
    PushStarted started;
    PushCallback done;
  };

  // The handshake, reads, dispatch, timers and the close: session.cpp, on the strand.
  void OpenBulkLane();
  void Pump();
  void Handle(v1::Envelope message);
  void Greet(const v1::Envelope& message);
  void Dispatch(v1::Envelope message);
  // Charges inbound_budget with what the decoder holds now (beyond kFreeInboundBytes) and keeps the
  // message deadline; false when the connection was refused (an error is queued, the close begun).
  bool AccountInbound();
  void ReleaseInbound();
  void OnMessageTimer();
  void DoRead();
  // While reading is paused: notices the client's end of stream or reset without reading its bytes.
  void WatchForClose();
  void OnWatch(const boost::system::error_code& ec);
  void ExpectTls();
  void RefusePlainText();
  static constexpr unsigned char kTlsHandshakeRecord = 22;
  void OnRead(const boost::system::error_code& ec, std::string_view framed, const Status& refused);
  boost::asio::ip::tcp::socket::executor_type executor() { return transport_->socket().get_executor(); }
  void ArmTimer(std::chrono::milliseconds after);
  void OnTimer();
  void BeginClose(std::string reason);
  void MaybeFinishClose();
  void CloseNow();
  void Touch() { last_activity_.store(std::chrono::steady_clock::now().time_since_epoch().count()); }
  std::chrono::steady_clock::time_point LastActivity() const {
    return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(last_activity_.load()));
  }
  void Log(std::string kind, std::string experiment, double duration_ms, std::string outcome) const;

  // The write path: session_writer.cpp. Reply queueing and flow control:
  // The PushChannel a handler gets: holds `session` weakly.
  static std::shared_ptr<PushChannel> MakeChannel(const std::shared_ptr<Session>& session);
  // A computed reply back on the strand: queued, or refused (an ErrorReply) when it would pass a limit.
  void OnReply(std::uint64_t id, std::string frame);
  // Removes `bytes` of replies from queued_bytes_ and outbound_budget. Under write_mu_.
  void ReleaseQueuedLocked(std::size_t bytes) REQUIRES(write_mu_);
  // Frames `reply` and queues it, logging it as the answer to a `kind` message.
  void SendLocal(const v1::Envelope& reply, std::string kind, std::string experiment);
  // Queues a framed reply; `charged`: its bytes are already charged to outbound_budget.
  void Enqueue(std::string frame, bool charged = false);
  // From any thread (PushChannel::PushParts): queues the push; calls nothing back from here.
  void QueuePush(PendingPush push);
  // Stops taking pushes and drops those queued (told kDropped). On the strand.
  void DropPushes();
  // Room for another request: replies queued or in service below send_queue_limit, bytes below
  // max_queued_bytes. Reading pauses without it.
  bool HasRoom() const;
  bool Writing() const;
  // The write loop. Each runs on the strand of `here` (Kick posts there first when needed).
  void Kick(Lane lane);
  // Books the next write if none is in flight and starts it when it belongs to `here`, or asks the
  // other lane to; returns the booked push's `started`, for the caller to tell outside the lock.
  PushStarted WriteNext(Lane here);
  Lane LaneOfNextLocked() const REQUIRES(write_mu_);
  void BookWriteLocked(Lane lane, PushStarted& started) REQUIRES(write_mu_);
  void StartWrite(Lane lane);
  void OnWrite(Lane lane, const boost::system::error_code& ec);

  std::shared_ptr<SessionTransport> transport_;
  // The bulk lane's descriptor of the same socket (SessionOptions::bulk_io), on a strand of that
  // io_context; null without one. Written only by the write that holds writing_.
  std::unique_ptr<boost::asio::ip::tcp::socket> bulk_socket_;
  bool transport_ready_ = false;  // TLS handshake done (at once for plain TCP): messages may flow
  boost::asio::steady_timer timer_;
  boost::asio::steady_timer message_timer_;  // the deadline of the message being received
  bool message_started_ = false;             // the decoder holds part of a message
  std::size_t inbound_charged_ = 0;          // charged to inbound_budget
  std::size_t inbound_peak_ = 0;             // the most the decoder held since it was last renewed
  bool unauthenticated_ = false;             // its Hello got role none
  std::string token_;                        // its Hello's token, checked again by Reauthenticate
  auth::Role role_ = auth::Role::kNone;      // what its Hello was granted
  std::chrono::steady_clock::time_point ready_at_;  // when its Hello was answered
  // The last read or write completed (kReady), in steady_clock ticks: written by both lanes.
  std::atomic<std::chrono::steady_clock::rep> last_activity_{0};
  HandlerFactory factory_;
  std::shared_ptr<ConnectionHandler> handler_;  // made after the Hello
  std::weak_ptr<ConnectionHandler> abandon_;    // told Abandoned() at the close (handler_ is gone by then)
  std::shared_ptr<const SessionOptions> options_;
  std::shared_ptr<ConnectionRegistry> registry_;
  std::string peer_;

  Phase phase_ = Phase::kAwaitingHello;
  std::string close_reason_;
  proto::FrameDecoder decoder_;
  Status refused_;  // what the transport refused (SessionTransport::ReadDone), answered as a framing error
  // At most this much of what a refused client sent is read before the close (not to reset it).
  static constexpr std::size_t kReadBufferBytes = 64 * 1024;
  bool reading_ = false;
  bool watching_ = false;       // WatchForClose's wait is pending
  bool peer_finished_ = false;  // the client closed its side
  std::size_t in_service_ = 0;  // requests handed to the handler whose reply has not come back

  mutable ts::Mutex write_mu_;
  bool accepting_pushes_ GUARDED_BY(write_mu_) = false;       // from the Hello's answer until the close begins
  bool write_closed_ GUARDED_BY(write_mu_) = false;           // CloseNow ran: nothing more is written
  std::deque<std::string> send_queue_ GUARDED_BY(write_mu_);  // framed replies, oldest first
  std::size_t queued_bytes_ GUARDED_BY(write_mu_) = 0;        // of the replies in send_queue_ and being written
  std::size_t writing_reply_bytes_ GUARDED_BY(write_mu_) = 0; // of the replies in writing_frames_
  std::deque<PendingPush> pushes_ GUARDED_BY(write_mu_);      // unsent pushes, at most one per key, oldest first
  bool writing_ GUARDED_BY(write_mu_) = false;
  // Owned by the lane whose write is in flight (writing_), untouched by the other.
  std::vector<std::string> writing_frames_;  // replies, then a push's head
  std::vector<SharedBytes> writing_parts_;   // a push's shared parts, after writing_frames_
  std::vector<boost::asio::const_buffer> writing_buffers_;  // what the write in flight refers to
  PushCallback writing_push_;                // its callback when it is a push
};

}  // namespace ts::net
