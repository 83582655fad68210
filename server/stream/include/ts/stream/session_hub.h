// Shared sessions (proto/README.md, "Shared sessions"): named groups of connections around one
// playback clock and one presenter camera.
//
// - Join creates an absent session (it then needs an experiment; its clock starts paused at the
//   record's start) or joins one (the experiment must match, or be ""). A creator always leads; a
//   joiner who asks to lead leads when nobody does. The joiner gets the whole state at once.
// - Only the lead moves the clock and the camera and hands the lead over (to a member).
// - Every change goes to every member's Listener as a Snapshot (the member that caused it too, so
//   that its own older unsent state is replaced). Snapshots carry a sequence number that grows with
//   every change of the session, so a listener can drop one that arrives after a newer one.
// - When the lead leaves (or its connection closes), the member that has been joined longest leads;
//   when the last member leaves, the session ends.
// - A member's Follow mode is its own (SetFollow): the hub keeps it; it does not change the state.
//
// Thread-safety: every method may be called from any thread. Listeners are called after the hub's
// lock is released, from the thread that made the change; they must not block.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ts/mutex.h"
#include "ts/proto/vocabulary.h"
#include "ts/status.h"
#include "ts/stream/playback_clock.h"
#include "ts/stream/server_clock.h"

namespace ts::stream {

using Follow = proto::Follow;
using CameraPose = proto::CameraPose;

// A session's state as members see it.
struct SessionSnapshot {
  std::string name;
  std::string experiment;
  PlaybackState playback;
  std::optional<CameraPose> camera;  // none until the lead sets one
  std::uint64_t lead_member_id = 0;  // 0: nobody leads
  std::uint32_t members = 0;
  std::uint64_t camera_version = 0;
  std::uint64_t sequence = 0;  // grows with every change of this session (not on the wire)
};

// What a session needs of its experiment to run a clock over it.
struct SessionRecord {
  double start_s = 0, end_s = 0;
  std::vector<double> keyframe_times_s;  // sorted: for Step
  bool live = false;                     // a live experiment: the clock may ride its edge
};

// A playback action (PlaybackRequest's oneof).
struct PlaybackAction {
  enum class Kind { kPlay, kSpeed, kSeek, kStep, kLoop, kRealTime, kGoLive };
  Kind kind = Kind::kPlay;
  double value = 0;  // play/loop/real_time: 0 or 1; speed; seek_s; step (whole number)
};

// Applies `action` to `clock` (`record_live`: whether its experiment is live, for go_live); errors
// name the PlaybackRequest field ("speed", "seek_s").
Result<bool> Apply(PlaybackClock& clock, const PlaybackAction& action, std::span<const double> keyframes,
                   bool record_live, double now);

class SessionHub {
 public:
  class Listener {
   public:
    virtual ~Listener() = default;
    virtual void OnSessionState(const SessionSnapshot& state) = 0;
  };

  struct Joined {
    std::uint64_t member_id = 0;
    bool leading = false;
    SessionSnapshot state;
  };

  explicit SessionHub(ServerClock now);
  SessionHub(const SessionHub&) = delete;
  SessionHub& operator=(const SessionHub&) = delete;

  // Whether `name` is a valid session name: [A-Za-z0-9_.-]{1,64}.
  static bool ValidName(const std::string& name);

  // Joins `name` (see above). `record` is that of `experiment`, used when the session is created.
  // Errors: kInvalidArgument "session" (bad name), "experiment" (none to create with, or another
  // than the session's).
  Result<Joined> Join(const std::string& name, const std::string& experiment, const SessionRecord& record, bool lead,
                      Follow follow, std::weak_ptr<Listener> listener);
  // Leaves; kNotFound "session" when `member` is not in it. Whoever leads afterwards is told.
  Result<bool> Leave(const std::string& name, std::uint64_t member);

  // The lead's actions. kNotFound "session" for a non-member, kPermissionDenied "session" for a
  // member who does not lead; HandOver: kNotFound "to_member_id" for a non-member target.
  Result<PlaybackState> Playback(const std::string& name, std::uint64_t member, const PlaybackAction& action);
  Result<std::uint64_t> SetCamera(const std::string& name, std::uint64_t member, const CameraPose& camera);
  Result<SessionSnapshot> HandOver(const std::string& name, std::uint64_t member, std::uint64_t to);
  Result<SessionSnapshot> SetFollow(const std::string& name, std::uint64_t member, Follow follow);

  // The state now (a clock that ran off its end reads as paused there), or nullopt.
  std::optional<SessionSnapshot> State(const std::string& name);
  // The record of live experiment `experiment` grew (or was closed: !record.live): every session on
  // it extends its clock and tells its members.
  void Extend(const std::string& experiment, const SessionRecord& record);
  std::optional<Follow> FollowOf(const std::string& name, std::uint64_t member);

  std::size_t size() const;

 private:
  struct Member {
    std::uint64_t id = 0;
    std::uint64_t joined = 0;  // order of joining: the longest-joined member takes over the lead
    Follow follow = Follow::kClockAndCamera;
    std::weak_ptr<Listener> listener;
  };
  struct Session {
    SessionSnapshot state;
    PlaybackClock clock{0, 0, 0, 0};
    std::vector<double> keyframe_times_s;
    bool live = false;  // its experiment is live
    std::map<std::uint64_t, Member> members;
  };
  using Notices = std::vector<std::pair<std::shared_ptr<Listener>, SessionSnapshot>>;

  // The session and the member, or the error for a non-member (and for a non-lead when `lead`).
  Result<Session*> Find(const std::string& name, std::uint64_t member, bool lead) REQUIRES(mu_);
  // Records a change: settles the clock into the snapshot, bumps the sequence, and collects the
  // notices for every member.
  void Changed(Session& s, Notices& notices) REQUIRES(mu_);
  static void Deliver(Notices& notices);

  ServerClock now_;
  mutable ts::Mutex mu_;
  std::map<std::string, Session> sessions_ GUARDED_BY(mu_);
  std::uint64_t next_member_ GUARDED_BY(mu_) = 1;
  std::uint64_t next_join_ GUARDED_BY(mu_) = 1;
};

}  // namespace ts::stream
