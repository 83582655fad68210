// The streaming client (proto/README.md, "Scenes", "Playback", "Shared sessions", "Clock sync"):
// one connection to tunnelsight-server with a reader thread, on which a client opens scenes and
// receives their keyframes, controls playback, and joins shared sessions. Requests are blocking
// calls returning the plain structs below (no protobuf here, like client.h); pushed keyframes and
// session states arrive on the reader thread and go to the callbacks in SceneClientOptions, or, when
// none is set, to bounded queues read with NextKeyframe / NextSessionState.
//
// Live experiments (proto/README.md, "Live experiments"): a scene on one grows as data arrives. Each
// SceneExtended push (SceneExtension) replaces the scene's keyframe times from its first_index on
// (SpliceKeyframeTimes) and brings the clock's new end; a Keyframe's index refers to the times after
// every extension received before it. Through the callbacks the two arrive in wire order; through the
// queues each queue keeps its own order only. PlaybackCommand::GoLive rides the newest data
// (PlaybackState.live); any other command leaves it.
//
// Keyframes come decoded: float values per field, quantized ones dequantized (value = offset + code
// * scale, computed in double and rounded once; the reserved top code is NaN), each field with the
// worst-case error the server stated for it (0 for float32).
//
// Clock: the client estimates the offset of the server's monotonic clock to its own (NTP-style:
// several ClockSync round trips, the one with the shortest round trip wins) at Connect, before a
// JoinSession, and every `clock_resync` after that; ExperimentTimeNow(state) is then the experiment
// time a PlaybackState shows right now, the same instant for every client that follows one clock.
//
// Thread-safety: every method may be called from any thread, several calls in flight at once.
// The callbacks run on the reader thread: they must not block or call this client.
// Failure: a server error is its Status (the connection stays usable); a broken connection is
// kUnavailable for every later call; a call past `request_timeout` is kUnavailable alone.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ts/client/grid.h"
#include "ts/client/tls_options.h"
#include "ts/proto/vocabulary.h"
#include "ts/status.h"

namespace ts::client {

using Encoding = proto::Encoding;
enum class Axis { kX, kY, kZ };

// What a scene needs (SceneSpec). At most one of box and plane; neither: the whole tunnel.
struct SceneSpec {
  struct Box {
    std::array<double, 3> lo_m{}, hi_m{};
  };
  struct Plane {
    Axis axis = Axis::kX;
    double position_m = 0;  // along `axis`
  };
  std::string experiment;
  std::vector<std::string> fields{"temperature"};
  std::optional<Box> box;
  std::optional<Plane> plane;  // the grid then has 1 point along its axis
  int nx = 32, ny = 8, nz = 8;
  Encoding encoding = Encoding::kFloat32;
  std::string method;           // "" = "trend" (the default)
  bool nearest_sensor = false;  // also the field "nearest_sensor_m"
};

// A playback clock (PlaybackState): the experiment time at server time T is
// playing ? clamp_or_loop(time_s + speed * (T - server_time_s)) : time_s.
using PlaybackState = proto::PlaybackState;

// The keyframes around a time (ts/proto/playback_time.h, BracketKeyframes): indices into
// SceneInfo.keyframe_times_s and where the time lies between them (0 at `before`, 1 at `after`).
// Outside the record the time is held at its first or last keyframe (before == after).
struct KeyframePair {
  std::size_t before = 0;
  std::size_t after = 0;
  float mix = 0;
  friend bool operator==(const KeyframePair&, const KeyframePair&) = default;
};
// The pair around `t_s` in increasing `times_s`; none when there are no keyframes.
std::optional<KeyframePair> BracketKeyframes(std::span<const double> times_s, double t_s);
// Where `t_s` lies between keyframe times `t0_s` and `t1_s`, clamped to [0, 1] (0 when equal).
float MixBetween(double t0_s, double t1_s, double t_s);

struct SceneInfo {
  std::uint32_t scene_id = 0;
  std::uint64_t spec_version = 0;
  Grid grid;
  std::vector<double> keyframe_times_s;
  PlaybackState playback;
};

// What a SceneExtended push says (a live scene's keyframe times grew).
struct SceneExtension {
  // Where the experiment's data ends now (DataExtent).
  struct Data {
    bool live = false;      // still recording; false in the last extension, sent when it closed
    double until_s = 0;     // experiment time of the newest reading row
    std::int64_t rows = 0;  // reading rows stored
  };
  std::uint32_t scene_id = 0;
  std::uint32_t first_index = 0;         // the first of the scene's keyframe times that changed
  std::vector<double> keyframe_times_s;  // the times from first_index on: they replace the held ones
  PlaybackState playback;                // the scene's clock with its new end
  Data data;
  double received_server_time_s = 0;  // server clock (ServerNow) when the newest rows were acknowledged
};

// Applies an extension to a scene's keyframe times: the entries from `first_index` on become `tail`
// (a late row may have inserted a time, so this is not always an append). kInvalidArgument, with
// `times` unchanged, when first_index lies beyond the end (an extension was missed) or the result
// does not increase.
Status SpliceKeyframeTimes(std::vector<double>& times, std::uint32_t first_index, std::span<const double> tail);

struct SceneUpdate {
  std::uint64_t spec_version = 0;
  Grid grid;
};

struct KeyframeField {
  std::string name;  // a spec field, or "nearest_sensor_m"
  std::string unit;
  Encoding encoding = Encoding::kFloat32;
  std::vector<float> values;  // grid.size(), decoded; NaN unknown
  double max_abs_error = 0;   // stated by the server: |value - float32 value| <= this
};

struct Keyframe {
  std::uint32_t scene_id = 0;
  std::uint64_t spec_version = 0;
  std::uint32_t index = 0;  // into SceneInfo.keyframe_times_s, as extended by the SceneExtensions before it
  double time_s = 0;
  Grid grid;
  std::vector<KeyframeField> fields;
  PlaybackState playback;      // the scene's clock when it was sent
  std::size_t wire_bytes = 0;  // its frame on the wire, header included
  std::chrono::steady_clock::time_point received;

  // The field named `name`, or nullptr.
  const KeyframeField* Field(std::string_view name) const;
};

// One PlaybackRequest action.
struct PlaybackCommand {
  enum class Kind { kPlay, kPause, kSpeed, kSeek, kStep, kLoop, kRealTime, kGoLive };
  Kind kind = Kind::kPlay;
  double value = 0;  // speed, seek_s, step (whole number), loop (0 or 1)

  static PlaybackCommand Play() { return {Kind::kPlay, 0}; }
  static PlaybackCommand Pause() { return {Kind::kPause, 0}; }
  static PlaybackCommand Speed(double speed) { return {Kind::kSpeed, speed}; }
  static PlaybackCommand Seek(double time_s) { return {Kind::kSeek, time_s}; }
  static PlaybackCommand Step(int keyframes) { return {Kind::kStep, static_cast<double>(keyframes)}; }
  static PlaybackCommand Loop(bool on) { return {Kind::kLoop, on ? 1.0 : 0.0}; }
  static PlaybackCommand RealTime() { return {Kind::kRealTime, 0}; }
  // Ride the newest data of a live experiment; on a closed one: seek to its end and pause.
  static PlaybackCommand GoLive() { return {Kind::kGoLive, 0}; }
};

using Follow = proto::Follow;
using CameraPose = proto::CameraPose;

struct SessionState {
  std::string name, experiment;
  PlaybackState playback;
  std::optional<CameraPose> camera;  // none until the lead sets one
  std::uint64_t lead_member_id = 0;  // 0: nobody leads
  std::uint32_t members = 0;
  std::uint64_t camera_version = 0;
};

struct SessionJoin {
  std::uint64_t member_id = 0;
  bool leading = false;
  SessionState state;
};

// server clock = local clock + offset_s.
struct ClockEstimate {
  double offset_s = 0;
  double round_trip_s = 0;  // of the round trip the estimate came from: its error is at most half
  int samples = 0;
};

struct SceneClientOptions {
  std::string token;  // Hello.token; "" for none
  std::string client_name = "tunnelsight-scene-client";
  std::chrono::milliseconds connect_timeout{5'000};
  TlsOptions tls;
  std::chrono::milliseconds request_timeout{60'000};
  std::chrono::milliseconds clock_resync{10'000};  // 0: only at Connect and JoinSession
  int clock_rounds = 8;                            // round trips per estimate
  std::size_t max_queued = 64;                     // per queue; the oldest queued keyframe (or state) is dropped beyond
  std::function<void(Keyframe)> on_keyframe;       // set: keyframes go here, not to the queue
  std::function<void(SessionState)> on_session_state;  // set: states go here, not to the queue
  // Set: extensions go here, not to the queue.
  std::function<void(SceneExtension)> on_scene_extended;
};

class SceneClient {
 public:
  // Connects, does the handshake and a first clock estimate.
  static Result<std::unique_ptr<SceneClient>> Connect(const std::string& host, std::uint16_t port,
                                                      SceneClientOptions options = {});
  ~SceneClient();
  SceneClient(const SceneClient&) = delete;
  SceneClient& operator=(const SceneClient&) = delete;

  // Opens a scene starting at `time_s` (paused), or following `session` (joined first).
  // `lookahead_s` 0: the server's default (2 s).
  Result<SceneInfo> OpenScene(const SceneSpec& spec, double time_s = 0, const std::string& session = {},
                              double lookahead_s = 0);
  Result<SceneUpdate> UpdateScene(std::uint32_t scene_id, const SceneSpec& spec);
  Status CloseScene(std::uint32_t scene_id);
  // A scene's own clock.
  Result<PlaybackState> Playback(std::uint32_t scene_id, const PlaybackCommand& command);
  // A shared session's clock (the lead only).
  Result<PlaybackState> SessionPlayback(const std::string& session, const PlaybackCommand& command);

  // Joins (creating when absent, then `experiment` is needed); re-estimates the clock first.
  Result<SessionJoin> JoinSession(const std::string& session, const std::string& experiment = {}, bool lead = false,
                                  Follow follow = Follow::kClockAndCamera);
  Status LeaveSession(const std::string& session);
  Result<std::uint64_t> SetCamera(const std::string& session, const CameraPose& camera);
  Result<SessionState> HandOver(const std::string& session, std::uint64_t to_member_id);
  Result<SessionState> SetFollow(const std::string& session, Follow follow);

  // `rounds` ClockSync round trips; the best becomes the current estimate.
  Result<ClockEstimate> SyncClock(int rounds = 8);
  std::optional<ClockEstimate> clock() const;
  // This client's monotonic clock in seconds, and the server's estimated from it.
  double LocalNow() const;
  double ServerNow() const;
  // The experiment time `state` shows now (by the estimated server clock).
  double ExperimentTimeNow(const PlaybackState& state) const;

  // The oldest queued push, waiting at most `timeout`; nullopt when none came.
  std::optional<Keyframe> NextKeyframe(std::chrono::milliseconds timeout);
  std::optional<SessionState> NextSessionState(std::chrono::milliseconds timeout);
  // Beyond max_queued the oldest is dropped: a queue reader that falls that far behind must reopen
  // its scene (SpliceKeyframeTimes refuses the first extension that no longer joins).
  std::optional<SceneExtension> NextSceneExtension(std::chrono::milliseconds timeout);

  std::uint64_t bytes_received() const;     // every byte read from the socket
  std::uint64_t keyframes_dropped() const;  // queue overflows and undecodable keyframes
  const std::string& server_version() const;
  const std::string& role() const;  // HelloReply.role
  // OK while the connection is usable.
  Status status() const;

  struct Impl;

 private:
  explicit SceneClient(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ts::client
