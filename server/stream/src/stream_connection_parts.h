// What the parts of StreamConnection share (stream_connection.cpp: requests in and out;
// scene_requests.cpp: open, update, close and playback; session_membership.cpp: shared sessions;
// keyframe_push.cpp: choosing, computing and pushing keyframes). Internal to ts_stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "ts/proto/envelope.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::stream::internal {

namespace v1 = ::tunnelsight::v1;

// How many keyframes beyond the one being sent are computed ahead.
inline constexpr std::size_t kPrefetch = 2;
// While a keyframe of a scene is queued or being written, its completion re-evaluates the scene:
// a wake-up is then only needed for a client too slow to take it (whose queued keyframe goes
// stale), and one this often is enough for that. At 16x, finer wake-ups cost two thread switches
// every 30 ms per scene for nothing.
inline constexpr double kBusyRecheckS = 0.25;

inline v1::Envelope Error(const Status& e) { return proto::MakeErrorReply(0, e); }
inline v1::Envelope Error(const Status& status, std::string field) {
  return proto::MakeErrorReply(0, status, std::move(field));
}

// The refusal of a request naming a scene this connection has not opened.
inline Status NoScene(std::uint32_t id) {
  return Status::NotFound("no scene " + std::to_string(id) + " on this connection", "scene_id");
}

// The push channel's keys: a newer push under a key replaces an unsent older one.
inline std::string SceneKey(std::uint32_t id) { return "scene:" + std::to_string(id); }
inline std::string SessionKey(const std::string& name) { return "session:" + name; }

}  // namespace ts::stream::internal
