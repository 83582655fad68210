// The viewer's scene on the server (proto/README.md, "Scenes" and "Playback"): one SceneClient
// connection with one scene of the fields the viewer renders, played by the server's clock. The
// render thread asks for the keyframe pair around the playback time (PairAt) and sends the
// timeline's commands (Control); keyframes arrive on the client's reader thread and are kept by
// index, those far from the playback time dropped.
//
// Shared sessions (proto/README.md, "Shared sessions"): with StreamSession the connection joins the
// session first and the scene follows the session's clock. A lead's Control moves the session's
// clock and PublishCamera its presenter camera; a follower's Control is refused (the lead drives
// it); session_state() is the newest state pushed (the presenter camera for a wall tile).
//
// The server going away: a keeper thread notices a broken connection within 50 ms, freezes the
// clock at the time shown, writes "lost the server at HOST:PORT: WHY; retrying" to the log stream
// and keeps trying (backoff 0.1 s doubling to 2 s). When the server answers again it opens the same
// scene (fields, cross-section field, encoding), in the same session, at the frozen time with the
// same playback (playing, speed, loop; a lead restores the session's clock and camera), writes
// "reconnected to HOST:PORT at t = T s" and lost() turns false. Meanwhile the held keyframes stay,
// so the last frame is still drawn.
//
// Live experiments (issue 19; live_edge.h): each SceneExtended push replaces the scene's keyframe
// times from its first_index on and drops the held keyframes from there (their indices now stand
// for other times; the server sends them again), brings the clock's new end and the data's edge
// (live_edge()). Control(GoLive()) rides the newest data: TimeNow() is then the clock's end, which
// grows with every extension; any other command leaves it (the server does that). A lost stream that
// rode the edge goes live again when it is back.
//
// Thread-safety: every method may be called from any thread.
// Failure: Open and Control return the server's Status; a keyframe that cannot be converted is
// dropped and kept as last_error(); while lost, Control and ShowFields are kUnavailable.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "convert.h"
#include "live_edge.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/mutex.h"
#include "ts/status.h"

namespace ts::viewer {

// The two keyframes around a time and where the time lies between them (playback.h's Bracket).
struct KeyframePairView {
  std::shared_ptr<const ViewerKeyframe> before, after;
  float mix = 0;
};

// The shared session a stream joins.
struct StreamSession {
  std::string name;
  bool lead = false;  // ask to lead (a creator leads anyway)
  client::Follow follow = client::Follow::kClock;
};

class SceneStream {
 public:
  // Connects to host:port and opens the viewer's scene (ViewerSceneSpec) paused at `time_s`, or
  // following `session` (joined first, created at the record's start when absent; time_s unused).
  // Loss and reconnection lines go to `log` (which must outlive the stream; default std::cerr).
  static Result<std::unique_ptr<SceneStream>> Open(const std::string& host, std::uint16_t port,
                                                   const client::TlsOptions& tls,
                                                   const client::ExperimentMetadata& metadata,
                                                   client::Encoding encoding, double time_s,
                                                   const std::optional<StreamSession>& session = std::nullopt,
                                                   std::ostream* log = nullptr);
  ~SceneStream();
  SceneStream(const SceneStream&) = delete;
  SceneStream& operator=(const SceneStream&) = delete;

  // Sends one playback action; the reply's state becomes the clock.
  Status Control(const client::PlaybackCommand& command);
  // The experiment time the clock shows now (by the estimated server clock).
  double TimeNow() const;
  client::PlaybackState playback() const;
  // The scene's keyframe times now (they grow on a live experiment: a copy).
  std::vector<double> keyframe_times_s() const;
  const client::Grid& grid() const { return info_.grid; }

  // The pair around `t_s` when both have arrived. Drops keyframes far from that pair.
  std::optional<KeyframePairView> PairAt(double t_s);
  // Waits until the pair around `t_s` has arrived (seeking the server there first when it is not
  // held). kUnavailable on timeout or a broken connection.
  // A clock riding the live edge is not moved: it waits for the pair at the edge's time then.
  Status SeekAndWait(double t_s, std::chrono::milliseconds timeout);
  // Riding the live edge: waits until the pair at the clock's time (its end, which may move
  // meanwhile) has arrived and returns that time. kUnavailable on timeout or a broken connection.
  Result<double> WaitForLiveEdge(std::chrono::milliseconds timeout);

  // The live experiment's data edge: from the metadata at Open, then from each extension; nullopt
  // when the experiment was never live while this stream watched it.
  std::optional<LiveEdge> live_edge() const;
  // The server's clock now (by the estimate), e.g. to say how old live_edge() is.
  double ServerNow() const;

  // Asks the server for `field` as well as what the viewer renders, for a cross-section ("": no
  // extra field), with UpdateScene: only what is shown is computed and sent. Keyframes of the
  // older spec are dropped as they arrive; the pair drawn meanwhile stays (SceneDrawer holds it).
  Status ShowField(const std::string& field);
  // As ShowField for several extra fields at once (a cross-section's field and its error estimate,
  // e.g. {"co", "co_error"}); those the viewer renders anyway are not asked twice. Empty: none.
  Status ShowFields(const std::vector<std::string>& fields);

  std::size_t held_keyframes() const;
  std::string last_error() const;

  // The session joined (nullopt: none), whether this viewer leads it, and its newest state.
  const std::optional<StreamSession>& session() const { return session_; }
  bool leading() const;
  std::optional<client::SessionState> session_state() const;
  // A lead's camera for its followers: sent when it moved (session_camera.h's PoseMoved) and at
  // most every 50 ms (20 Hz); otherwise nothing is sent. OK without a session or when not leading.
  Status PublishCamera(const client::CameraPose& pose);

  // Whether the server is lost now, and the line saying so ("" when not lost).
  bool lost() const;
  std::string lost_note() const;
  // Reconnections so far.
  int reconnections() const;

 private:
  // A push held until its connection's scene is the current one.
  using Pending = std::variant<client::SceneExtension, std::shared_ptr<const ViewerKeyframe>>;

  SceneStream() = default;
  // `connection`: the Connect that set this callback up (1, 2, ... in order).
  void OnKeyframe(std::uint64_t connection, client::Keyframe keyframe);
  void OnSessionState(client::SessionState state);
  void OnSceneExtended(std::uint64_t connection, client::SceneExtension extension);
  // Splices `extension` into the keyframe times and the clock (live_edge.h).
  void ApplyExtensionLocked(const client::SceneExtension& extension) REQUIRES(mutex_);
  void PendLocked(std::uint64_t connection, Pending push) REQUIRES(mutex_);
  bool HasPairLocked(double t_s) const REQUIRES(mutex_);
  std::shared_ptr<client::SceneClient> Client() const;
  // Connects, joins the session and opens the scene with `spec` at `time_s`; on success the new
  // client and scene replace the old ones.
  Status Connect(const client::SceneSpec& spec, double time_s);
  // After a reconnection: the playback (and a lead's camera) as they were when the server was lost.
  Status Restore(const client::PlaybackState& was, double time_s);
  void Keep();  // the keeper thread

  std::string host_;
  std::uint16_t port_ = 0;
  client::TlsOptions tls_;
  std::optional<StreamSession> session_;
  std::ostream* log_ = nullptr;

  std::shared_ptr<client::SceneClient> client_ GUARDED_BY(mutex_);  // replaced on reconnection
  client::SceneInfo info_;                         // as first opened (the grid does not change; the times are times_)
  std::uint32_t scene_id_ GUARDED_BY(mutex_) = 0;  // on the current connection
  client::SceneSpec base_spec_;  // what the viewer renders, without a cross-section's field
  std::vector<std::string> shown_fields_ GUARDED_BY(mutex_);  // the cross-section's extra fields
  bool leading_ = false;
  std::optional<client::SessionState> session_state_;
  std::optional<client::CameraPose> published_;
  std::chrono::steady_clock::time_point published_at_{};

  bool lost_ = false;
  double lost_time_s_ = 0;
  client::PlaybackState lost_state_;
  std::string lost_note_;
  int reconnections_ = 0;
  bool stop_ = false;
  ts::CondVar keeper_wake_;
  std::thread keeper_;

  mutable ts::Mutex mutex_;
  ts::CondVar arrived_;
  client::PlaybackState state_ GUARDED_BY(mutex_);  // the newest by version
  std::map<std::uint32_t, std::shared_ptr<const ViewerKeyframe>> keyframes_ GUARDED_BY(mutex_);  // by index
  std::vector<double> times_ GUARDED_BY(mutex_);  // the current scene's keyframe times, as extended
  std::optional<LiveEdge> live_edge_ GUARDED_BY(mutex_);
  // What a connection whose scene is still being opened pushed (keyframes and extensions, in
  // order): applied once it is the current one (Connect).
  std::vector<Pending> pending_ GUARDED_BY(mutex_);
  std::uint64_t pending_connection_ GUARDED_BY(mutex_) = 0;
  std::uint64_t spec_version_ GUARDED_BY(mutex_) = 0;  // keyframes of an older spec are dropped
  // Connections made so far, and the one whose scene is the current one. A keyframe from a newer
  // connection (arriving while it opens its scene) is kept; one from an older connection is not.
  std::uint64_t connections_made_ GUARDED_BY(mutex_) = 0;
  std::uint64_t connection_ GUARDED_BY(mutex_) = 0;
  std::string last_error_ GUARDED_BY(mutex_);
};

}  // namespace ts::viewer
