// The experiment time a PlaybackState (tunnelsight.proto) shows at a server time: the protocol's
// one definition, used by the server's playback clock and by every client that follows a clock, so
// that both sides agree to the last bit.
//   playing ? clamp_or_loop(time_s + speed * (now - server_time_s)) : time_s
// Pure function, thread-safe.
#pragma once

namespace ts::proto {

struct PlaybackTerms {
  bool playing = false;
  double speed = 1;
  bool loop = false;
  double time_s = 0, server_time_s = 0, start_s = 0, end_s = 0;
};

// Clamped to [start_s, end_s] without loop; wrapped into [start_s, end_s) with it (start_s when the
// record has no length).
double PlaybackTimeAt(const PlaybackTerms& clock, double now_s);

}  // namespace ts::proto
