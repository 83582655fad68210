#include "ts/stream/session_hub.h"

#include <cmath>

namespace ts::stream {
namespace {

constexpr std::size_t kMaxNameBytes = 64;

}  // namespace

Result<bool> Apply(PlaybackClock& clock, const PlaybackAction& action, std::span<const double> keyframes,
                   bool record_live, double now) {
  switch (action.kind) {
    case PlaybackAction::Kind::kPlay:
      clock.Play(action.value != 0, now);
      return true;
    case PlaybackAction::Kind::kSpeed:
      return clock.SetSpeed(action.value, now);
    case PlaybackAction::Kind::kSeek:
      return clock.Seek(action.value, now);
    case PlaybackAction::Kind::kStep: {
      if (!std::isfinite(action.value) || std::fabs(action.value) > 1e6) {
        return Status::InvalidArgument("step must be a whole number of keyframes", "step");
      }
      clock.Step(static_cast<int>(action.value), keyframes, now);
      return true;
    }
    case PlaybackAction::Kind::kLoop:
      clock.SetLoop(action.value != 0, now);
      return true;
    case PlaybackAction::Kind::kRealTime:
      if (action.value != 0) {
        clock.RealTime(now);
      } else {
        clock.Play(false, now);
      }
      return true;
    case PlaybackAction::Kind::kGoLive:
      clock.GoLive(record_live && action.value != 0, now);
      return true;
  }
  return Status::InvalidArgument("the playback request carries no action", "action");
}

SessionHub::SessionHub(ServerClock now) : now_(std::move(now)) {}

bool SessionHub::ValidName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameBytes) return false;
  for (char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

void SessionHub::Changed(Session& s, Notices& notices) {
  s.clock.Settle(now_());
  s.state.playback = s.clock.state();
  s.state.members = static_cast<std::uint32_t>(s.members.size());
  ++s.state.sequence;
  for (const auto& [id, m] : s.members) {
    if (auto l = m.listener.lock()) notices.emplace_back(std::move(l), s.state);
  }
}

void SessionHub::Deliver(Notices& notices) {
  for (auto& [listener, state] : notices) listener->OnSessionState(state);
}

Result<SessionHub::Joined> SessionHub::Join(const std::string& name, const std::string& experiment,
                                            const SessionRecord& record, bool lead, Follow follow,
                                            std::weak_ptr<Listener> listener) {
  if (!ValidName(name)) {
    return Status::InvalidArgument("session names are 1 to 64 of A-Z a-z 0-9 _ . -, not '" + name + "'", "session");
  }
  Notices notices;
  Joined joined;
  {
    ts::MutexLock lock(mu_);
    auto it = sessions_.find(name);
    if (it == sessions_.end()) {
      if (experiment.empty()) {
        return Status::InvalidArgument("there is no session '" + name + "': creating it needs an experiment",
                                       "experiment");
      }
      Session s;
      s.state.name = name;
      s.state.experiment = experiment;
      s.clock = PlaybackClock(record.start_s, record.end_s, record.start_s, now_());
      s.keyframe_times_s = record.keyframe_times_s;
      s.live = record.live;
      it = sessions_.emplace(name, std::move(s)).first;
      lead = true;  // a creator always leads
    } else if (!experiment.empty() && experiment != it->second.state.experiment) {
      return Status::InvalidArgument(
          "session '" + name + "' is on experiment '" + it->second.state.experiment + "', not '" + experiment + "'",
          "experiment");
    }
    Session& s = it->second;
    const std::uint64_t id = next_member_++;
    s.members.emplace(id, Member{id, next_join_++, follow, std::move(listener)});
    if (lead && s.state.lead_member_id == 0) s.state.lead_member_id = id;
    Changed(s, notices);
    joined.member_id = id;
    joined.leading = s.state.lead_member_id == id;
    joined.state = s.state;
  }
  Deliver(notices);
  return joined;
}

Result<SessionHub::Session*> SessionHub::Find(const std::string& name, std::uint64_t member, bool lead) {
  auto it = sessions_.find(name);
  if (it == sessions_.end() || it->second.members.count(member) == 0) {
    return Status::NotFound("this connection is not a member of session '" + name + "'", "session");
  }
  Session& s = it->second;
  if (lead && s.state.lead_member_id != member) {
    return Status::PermissionDenied(
        "only the lead of session '" + name + "' (member " + std::to_string(s.state.lead_member_id) + ") may do that",
        "session");
  }
  return &s;
}

Result<bool> SessionHub::Leave(const std::string& name, std::uint64_t member) {
  Notices notices;
  {
    ts::MutexLock lock(mu_);
    auto found = Find(name, member, false);
    if (!found.ok()) return found.status();
    Session& s = *found.value();
    s.members.erase(member);
    if (s.members.empty()) {
      sessions_.erase(name);
      return true;
    }
    if (s.state.lead_member_id == member) {
      // The longest-joined member leads on.
      const Member* next = nullptr;
      for (const auto& [id, m] : s.members) {
        if (next == nullptr || m.joined < next->joined) next = &m;
      }
      s.state.lead_member_id = next->id;
    }
    Changed(s, notices);
  }
  Deliver(notices);
  return true;
}

Result<PlaybackState> SessionHub::Playback(const std::string& name, std::uint64_t member,
                                           const PlaybackAction& action) {
  Notices notices;
  PlaybackState state;
  {
    ts::MutexLock lock(mu_);
    auto found = Find(name, member, true);
    if (!found.ok()) return found.status();
    Session& s = *found.value();
    auto applied = Apply(s.clock, action, s.keyframe_times_s, s.live, now_());
    if (!applied.ok()) return applied.status();
    Changed(s, notices);
    state = s.state.playback;
  }
  Deliver(notices);
  return state;
}

Result<std::uint64_t> SessionHub::SetCamera(const std::string& name, std::uint64_t member, const CameraPose& camera) {
  Notices notices;
  std::uint64_t version = 0;
  {
    ts::MutexLock lock(mu_);
    auto found = Find(name, member, true);
    if (!found.ok()) return found.status();
    Session& s = *found.value();
    s.state.camera = camera;
    version = ++s.state.camera_version;
    Changed(s, notices);
  }
  Deliver(notices);
  return version;
}

Result<SessionSnapshot> SessionHub::HandOver(const std::string& name, std::uint64_t member, std::uint64_t to) {
  Notices notices;
  SessionSnapshot state;
  {
    ts::MutexLock lock(mu_);
    auto found = Find(name, member, true);
    if (!found.ok()) return found.status();
    Session& s = *found.value();
    if (s.members.count(to) == 0) {
      return Status::NotFound("member " + std::to_string(to) + " is not in session '" + name + "'", "to_member_id");
    }
    s.state.lead_member_id = to;
    Changed(s, notices);
    state = s.state;
  }
  Deliver(notices);
  return state;
}

Result<SessionSnapshot> SessionHub::SetFollow(const std::string& name, std::uint64_t member, Follow follow) {
  ts::MutexLock lock(mu_);
  auto found = Find(name, member, false);
  if (!found.ok()) return found.status();
  Session& s = *found.value();
  s.members[member].follow = follow;
  return s.state;
}

void SessionHub::Extend(const std::string& experiment, const SessionRecord& record) {
  Notices notices;
  {
    ts::MutexLock lock(mu_);
    for (auto& [name, s] : sessions_) {
      if (s.state.experiment != experiment) continue;
      s.clock.Extend(record.start_s, record.end_s, record.live, now_());
      s.keyframe_times_s = record.keyframe_times_s;
      s.live = record.live;
      Changed(s, notices);
    }
  }
  Deliver(notices);
}

std::optional<SessionSnapshot> SessionHub::State(const std::string& name) {
  Notices notices;
  std::optional<SessionSnapshot> state;
  {
    ts::MutexLock lock(mu_);
    auto it = sessions_.find(name);
    if (it == sessions_.end()) return std::nullopt;
    Session& s = it->second;
    // A clock that ran off its end is now paused there: a change every member hears of.
    if (s.clock.Settle(now_())) Changed(s, notices);
    state = s.state;
  }
  Deliver(notices);
  return state;
}

std::optional<Follow> SessionHub::FollowOf(const std::string& name, std::uint64_t member) {
  ts::MutexLock lock(mu_);
  auto it = sessions_.find(name);
  if (it == sessions_.end()) return std::nullopt;
  auto m = it->second.members.find(member);
  if (m == it->second.members.end()) return std::nullopt;
  return m->second.follow;
}

std::size_t SessionHub::size() const {
  ts::MutexLock lock(mu_);
  return sessions_.size();
}

}  // namespace ts::stream
