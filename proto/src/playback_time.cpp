#include "ts/proto/playback_time.h"

#include <algorithm>
#include <cmath>

namespace ts::proto {

double PlaybackTimeAt(const PlaybackTerms& clock, double now_s) {
  if (!clock.playing) return clock.time_s;
  const double raw = clock.time_s + clock.speed * (now_s - clock.server_time_s);
  if (!clock.loop) return std::clamp(raw, clock.start_s, clock.end_s);
  const double span = clock.end_s - clock.start_s;
  if (!(span > 0)) return clock.start_s;
  double into = std::fmod(raw - clock.start_s, span);
  if (into < 0) into += span;
  return clock.start_s + into;
}

}  // namespace ts::proto
