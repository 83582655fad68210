// The write path of a Session (ts/net/session.h): replies framed and queued under the per-connection
// and server-wide byte limits (a reply that would pass one is replaced by an ErrorReply), pushes
// queued under their replace key, the room that lets reading go on (flow control), and the write
// loop: one gathered write in flight per connection, on the network lane (the strand) or the bulk
// lane (a second descriptor on SessionOptions::bulk_io), each completion booking the next write.
// The rest of the session (the handshake, reads, dispatch, timers, the close) is session.cpp.
//
// Thread-safety: the write queues are guarded by write_mu_, which is never held while calling out;
// QueuePush may run on any thread, the write loop on either lane's strand, the rest on the strand.
// Failure: a failed write closes the session on its strand; a push that is not written (replaced,
// dropped at the close, a failed write) is told so through its callback, never from inside PushParts.
#include <algorithm>
#include <optional>
#include <vector>

#include "session_text.h"
#include "ts/net/session.h"

namespace ts::net {

namespace asio = boost::asio;
using internal::CutErrorText;
using internal::Mib;
using internal::Outcome;

void PushChannel::Push(std::string key, const v1::Envelope& message, PushCallback done) {
  auto frame = proto::EncodeFrame(message);
  if (!frame.ok()) {
    if (done) done(PushOutcome::kDropped);
    return;
  }
  PushFrame(std::move(key), std::move(frame).value(), std::move(done));
}

void PushChannel::PushFrame(std::string key, std::string frame, PushCallback done) {
  PushParts(std::move(key), std::move(frame), {}, PushLane::kPrompt, nullptr, std::move(done));
}

// The handler's way back to its session: holds it weakly, so a handler that outlives its
// connection pushes into nothing rather than keeping the socket alive.
class Session::Channel final : public PushChannel {
 public:
  explicit Channel(const std::shared_ptr<Session>& session) : session_(session), executor_(session->executor()) {}

  void PushParts(std::string key, std::string head, std::vector<SharedBytes> parts, PushLane lane,
                 PushStarted started, PushCallback done) override {
    PendingPush push{std::move(key), std::move(head), std::move(parts), lane, std::move(started), std::move(done)};
    if (auto self = session_.lock()) {
      self->QueuePush(std::move(push));
      return;
    }
    // Not told from here: the caller may hold a lock its callback takes. The strand's executor
    // stays valid while the io_context lives, even after the session is gone.
    if (push.done) asio::post(executor_, [done = std::move(push.done)] { done(PushOutcome::kDropped); });
  }

 private:
  std::weak_ptr<Session> session_;
  asio::ip::tcp::socket::executor_type executor_;
};

std::shared_ptr<PushChannel> Session::MakeChannel(const std::shared_ptr<Session>& session) {
  return std::make_shared<Channel>(session);
}

void Session::OnReply(std::uint64_t id, std::string frame) {
  --in_service_;
  if (phase_ == Phase::kClosed) return;
  if (!frame.empty()) {
    // Replies wait for a client that may not read: their bytes are bounded per connection (one
    // reply always fits) and server-wide; one that would pass a bound is refused, not queued.
    std::string refusal;
    bool charged = false;
    {
      ts::MutexLock lock(write_mu_);
      if (queued_bytes_ > 0 && queued_bytes_ + frame.size() > options_->max_queued_bytes) {
        refusal = "the reply (" + std::to_string(frame.size()) + " bytes) is not sent: this connection has " +
                  std::to_string(queued_bytes_) + " bytes of replies the client has not read, its limit is " +
                  Mib(options_->max_queued_bytes) + " (--max-queued-mib-per-connection)";
      } else if (const auto& budget = options_->outbound_budget; budget && !budget->TryCharge(frame.size())) {
        refusal = "the reply (" + std::to_string(frame.size()) + " bytes) is not sent: the server holds " +
                  std::to_string(budget->used()) + " bytes of replies its clients have not read, its limit is " +
                  Mib(budget->limit()) + " (" + budget->flag() + ")";
      } else {
        charged = options_->outbound_budget != nullptr;
      }
    }
    if (!refusal.empty()) {
      frame.clear();
      frame.shrink_to_fit();
      SendLocal(proto::MakeErrorReply(id, Status::ResourceExhausted(refusal)), "send_queue", "");
    } else {
      Enqueue(std::move(frame), charged);
    }
  }
  Pump();
}

void Session::SendLocal(const v1::Envelope& reply, std::string kind, std::string experiment) {
  if (phase_ == Phase::kClosed) return;
  v1::Envelope cut = reply;
  CutErrorText(cut, kMaxEchoedBytes);
  auto frame = proto::EncodeFrame(cut, options_->max_message_bytes);
  Log(std::move(kind), std::move(experiment), 0.0, Outcome(cut));
  if (frame.ok()) Enqueue(std::move(frame).value());
}

void Session::Enqueue(std::string frame, bool charged) {
  {
    ts::MutexLock lock(write_mu_);
    if (write_closed_) {
      if (charged) options_->outbound_budget->Release(frame.size());
      return;
    }
    if (!charged && options_->outbound_budget) options_->outbound_budget->ForceCharge(frame.size());
    queued_bytes_ += frame.size();
    send_queue_.push_back(std::move(frame));
  }
  if (PushStarted started = WriteNext(Lane::kNetwork)) started();
}

void Session::ReleaseQueuedLocked(std::size_t bytes) {
  queued_bytes_ -= bytes;
  if (options_->outbound_budget) options_->outbound_budget->Release(bytes);
}

void Session::QueuePush(PendingPush push) {
  // A push refused here (replaced, or the connection is closing) is told so from the strand, never
  // from inside PushParts: its caller may hold a lock that the callback takes.
  PushCallback refused;
  PushOutcome outcome = PushOutcome::kDropped;
  std::optional<Lane> kick;
  {
    ts::MutexLock lock(write_mu_);
    if (!accepting_pushes_) {
      refused = std::move(push.done);
    } else {
      auto same = std::find_if(pushes_.begin(), pushes_.end(), [&](const PendingPush& p) { return p.key == push.key; });
      if (same != pushes_.end()) {
        // The newer one takes the older one's place: it is the same stream, one step later.
        refused = std::move(same->done);
        outcome = PushOutcome::kReplaced;
        *same = std::move(push);
      } else {
        pushes_.push_back(std::move(push));
      }
      if (!writing_) kick = LaneOfNextLocked();
    }
  }
  if (refused) asio::post(executor(), [refused = std::move(refused), outcome] { refused(outcome); });
  if (kick) Kick(*kick);
}

void Session::DropPushes() {
  std::deque<PendingPush> dropped;
  {
    ts::MutexLock lock(write_mu_);
    accepting_pushes_ = false;
    dropped.swap(pushes_);
  }
  for (PendingPush& p : dropped) {
    if (p.done) p.done(PushOutcome::kDropped);
  }
}

bool Session::HasRoom() const {
  ts::MutexLock lock(write_mu_);
  return in_service_ + send_queue_.size() < options_->send_queue_limit && queued_bytes_ < options_->max_queued_bytes;
}

bool Session::Writing() const {
  ts::MutexLock lock(write_mu_);
  return writing_;
}

// Replies go before pushes: an answer is what a client waits for, and pushes are replaceable. A
// push goes on the bulk lane when it was pushed for it and no reply waits; one gathered write on the
// network lane takes the queued replies (a few) and then the first push, so that the keyframe a
// request asked for (a seek) leaves with its reply rather than a turn of the network thread later.
Session::Lane Session::LaneOfNextLocked() const {
  const bool bulk = bulk_socket_ && send_queue_.empty() && !pushes_.empty() && pushes_.front().lane == PushLane::kBulk;
  return bulk ? Lane::kBulk : Lane::kNetwork;
}

void Session::Kick(Lane lane) {
  auto next = [self = shared_from_this(), lane] {
    if (PushStarted started = self->WriteNext(lane)) started();
  };
  if (lane == Lane::kBulk) {
    asio::post(bulk_socket_->get_executor(), std::move(next));
  } else {
    asio::post(executor(), std::move(next));
  }
}

PushStarted Session::WriteNext(Lane here) {
  PushStarted started;
  Lane lane = here;
  {
    ts::MutexLock lock(write_mu_);
    if (writing_ || write_closed_ || (send_queue_.empty() && pushes_.empty())) return nullptr;
    lane = LaneOfNextLocked();
    if (lane == here) BookWriteLocked(lane, started);
  }
  if (lane != here) {
    Kick(lane);  // the other lane's turn: it books the write itself
    return nullptr;
  }
  StartWrite(lane);
  return started;
}

void Session::BookWriteLocked(Lane lane, PushStarted& started) {
  constexpr std::size_t kMaxRepliesPerWrite = 4;
  writing_frames_.clear();
  writing_reply_bytes_ = 0;
  while (lane == Lane::kNetwork && !send_queue_.empty() && writing_frames_.size() < kMaxRepliesPerWrite) {
    writing_reply_bytes_ += send_queue_.front().size();
    writing_frames_.push_back(std::move(send_queue_.front()));
    send_queue_.pop_front();
  }
  writing_parts_.clear();
  writing_push_ = nullptr;
  if (!pushes_.empty()) {
    PendingPush push = std::move(pushes_.front());
    pushes_.pop_front();
    writing_frames_.push_back(std::move(push.head));
    writing_parts_ = std::move(push.parts);
    writing_push_ = std::move(push.done);
    started = std::move(push.started);
  }
  writing_ = true;
  // One gathered write of the frames and the shared parts: the parts' bytes are never copied here.
  writing_buffers_.clear();
  for (const std::string& frame : writing_frames_) writing_buffers_.push_back(asio::buffer(frame));
  for (const SharedBytes& part : writing_parts_) writing_buffers_.push_back(asio::buffer(*part));
}

// On the lane's strand, outside write_mu_: the booked write's buffers belong to this lane until its
// completion. Asio tries the write at once, so even the first system call runs on the lane's thread.
void Session::StartWrite(Lane lane) {
  auto self = shared_from_this();
  if (lane == Lane::kBulk) {
    asio::async_write(*bulk_socket_, writing_buffers_, transport::LargeWrites(),
                      [self](const boost::system::error_code& ec, std::size_t) { self->OnWrite(Lane::kBulk, ec); });
  } else {
    transport_->AsyncWrite(writing_buffers_,
                           [self](const boost::system::error_code& ec) { self->OnWrite(Lane::kNetwork, ec); });
  }
}

// On the strand of `lane`. The next write starts before the finished push's callback runs, so the
// socket stays busy; then the callback, then the next push's `started` (a sender tracks what is in
// flight in that order).
void Session::OnWrite(Lane lane, const boost::system::error_code& ec) {
  PushCallback push;
  std::vector<std::string> frames;  // a big reply's bytes and a keyframe's records are let go of
  std::vector<SharedBytes> parts;   // outside the lock, not kept until the next write
  bool closed = false;
  bool closing = false;
  {
    ts::MutexLock lock(write_mu_);
    writing_ = false;
    ReleaseQueuedLocked(writing_reply_bytes_);
    writing_reply_bytes_ = 0;
    push = std::move(writing_push_);
    writing_push_ = nullptr;
    frames.swap(writing_frames_);
    parts.swap(writing_parts_);
    writing_buffers_.clear();
    closed = write_closed_;
    closing = !accepting_pushes_;
  }
  if (ec || closed) {
    if (push) push(PushOutcome::kDropped);
    if (!closed) {
      // The socket failed: the session closes on its strand.
      asio::post(executor(), [self = shared_from_this()] { self->CloseNow(); });
    }
    return;
  }
  // Not a re-armed timer per write: at thousands of keyframes a second that churn costs more than
  // the bookkeeping it replaces. The idle timer checks this when it fires.
  Touch();
  PushStarted started = WriteNext(lane);
  if (push) push(PushOutcome::kWritten);
  if (started) started();
  if (lane == Lane::kNetwork) {
    Pump();  // replies went out: room to read again, or a close may finish
  } else if (closing) {
    asio::post(executor(), [self = shared_from_this()] { self->Pump(); });
  }
}

}  // namespace ts::net
