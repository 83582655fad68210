// The seam between a connection (ts::net::Session) and whatever serves it: a ConnectionHandler made
// per connection once the handshake is done, told of every request and of the close, and a
// PushChannel through which it sends unrequested messages (keyframes, session states) from any
// thread.
//
// Pushes carry a replace key: a push with the key of an unsent earlier one takes its place in the
// queue, and the earlier one is dropped. A connection therefore holds at most one unsent push per
// key (plus the one being written), so a client that stops reading never grows the server's memory
// past that, and other connections never wait for it. Each push's callback says whether it reached
// the socket, was replaced, or was dropped because the connection is closing, so a sender can track
// what the client really has (and stops sending on a close).
//
// A push is written as a small head of its own followed by shared, immutable parts (PushParts), so
// a big keyframe's records, shared by every connection that sends them, are never copied per send.
// A push may say when it starts going to the socket (`started`): from then on it is no longer
// replaceable, and its sender may queue the next one under the same key, which keeps the socket
// busy while still holding at most one unsent push per key.
//
// Thread-safety: PushChannel methods may be called from any thread, also with the caller's own
// locks held: a push's callbacks are never called from inside them. Callbacks run on one of the
// connection's write lanes (its strand, or its bulk lane's strand: a keyframe stream's callbacks
// stay on the bulk lane) and must not block. ConnectionHandler methods are called on the strand.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ts/auth/role.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::net {

namespace v1 = ::tunnelsight::v1;

// Who a connection is, from its socket and its Hello token. A plain value.
struct ConnectionContext {
  std::string peer;                     // "127.0.0.1:50312"
  auth::Role role = auth::Role::kRead;  // from the token; kRead when the server checks none
  std::string token_id;                 // a short, non-secret name of the token ("" for none), for logs
};

// Receives a request's reply; call it exactly once, from any thread.
using ReplyCallback = std::function<void(v1::Envelope reply)>;
enum class PushOutcome {
  kWritten,   // the whole frame went to the socket
  kReplaced,  // a newer push with the same key took its place before it was sent
  kDropped,   // the connection is closing or closed: it was not (fully) sent, and nothing more will be
};
// Told once what became of a push.
using PushCallback = std::function<void(PushOutcome outcome)>;
// Told, at most once and before the PushCallback, that the push's first byte goes to the socket now.
using PushStarted = std::function<void()>;
// Immutable bytes shared between pushes (and connections); a push keeps them alive until written.
using SharedBytes = std::shared_ptr<const std::string>;

// Which threads write a push when the server has a bulk lane (SessionOptions::bulk_io): kBulk for
// streaming keyframes sent ahead of need; kPrompt for what a client is waiting for now (the
// keyframes at the playback time after a seek, shared-session states), written by the network
// threads as replies are, rather than queued behind other connections' bulk writes.
enum class PushLane { kPrompt, kBulk };

class PushChannel {
 public:
  virtual ~PushChannel() = default;

  // Queues `frame` (one framed Envelope with request_id 0, see proto::EncodeFrame; on the prompt
  // lane) under `key`,
  // replacing an unsent push of the same key (whose callback then gets kReplaced). After the
  // connection began closing, `done(kDropped)` comes at once. `done` may be empty.
  void PushFrame(std::string key, std::string frame, PushCallback done);
  // As PushFrame, the frame being `head` followed by every one of `parts` (none null): the parts
  // are shared, not copied, and written on `lane`. `started` (may be empty) is told when the write
  // of this push begins; a push that is replaced or dropped before that never tells it. A push's
  // `started` comes before its `done`, but the `done` of the push before it may come after it
  // (the two were written on different lanes): a sender counts both as in flight until each is done.
  virtual void PushParts(std::string key, std::string head, std::vector<SharedBytes> parts, PushLane lane,
                         PushStarted started, PushCallback done) = 0;
  // As PushFrame, framing `message` first; a message too large to frame is dropped (kDropped).
  void Push(std::string key, const v1::Envelope& message, PushCallback done);
};

class ConnectionHandler {
 public:
  virtual ~ConnectionHandler() = default;

  // Serves one request. Must not block: post the work elsewhere and call `done` once.
  virtual void Handle(v1::Envelope request, ReplyCallback done) = 0;
  // The connection began closing (the client left, a timeout, a framing error, or the server
  // shuts down): pushes are dropped from now on, and requests already handed over still get their
  // replies. Called once; the handler should stop its streams and let go of what it holds.
  virtual void Closed() = 0;
  // The connection is closed for good (after Closed): no reply can reach the client any more, so
  // work still queued or running for it may be dropped or stopped; the `done` of a request it drops
  // must still be called (its reply goes nowhere). Called at most once, on the strand, as long as
  // the handler is alive. The default keeps computing what was asked.
  virtual void Abandoned() {}
};

// Makes the handler of a connection whose handshake succeeded. Called on the connection's strand.
using HandlerFactory =
    std::function<std::shared_ptr<ConnectionHandler>(const ConnectionContext& context, std::shared_ptr<PushChannel>)>;

}  // namespace ts::net
