// The streaming protocol's plain vocabulary (tunnelsight.proto: Encoding, Follow, CameraPose,
// PlaybackState), declared once for both sides: the client library (ts/client/scene_client.h) and
// the server's stream layer (ts/stream/*) use these types, so a value means the same on either
// end. No protobuf here; the wire mapping is ts/proto/vocabulary_wire.h. Plain values.
#pragma once

#include <array>
#include <cstdint>

namespace ts::proto {

// How a keyframe's values travel (proto/README.md, "Frame encodings").
enum class Encoding { kFloat32, kQuant16, kQuant8 };

// What a session member follows of the lead.
enum class Follow { kClockAndCamera, kClock, kDetached };

struct CameraPose {
  std::array<double, 3> eye_m{}, look_at_m{}, up{0, 0, 1};
  double fov_y_deg = 60;
};

// A playback clock: the experiment time at server time T is
//   playing ? clamp_or_loop(time_s + speed * (T - server_time_s)) : time_s   (playback_time.h).
struct PlaybackState {
  bool playing = false;
  double speed = 1;
  bool loop = false;
  double time_s = 0;         // the experiment time at server_time_s
  double server_time_s = 0;  // server seconds
  double start_s = 0, end_s = 0;
  std::uint64_t version = 0;  // grows with every change; a server's clocks start at 1
  bool live = false;          // riding the live edge: the time is end_s (PlaybackRequest.go_live)

  double TimeAt(double server_time_s) const;
};

}  // namespace ts::proto
