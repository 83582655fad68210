// Keeping B's scene on the server at the time the split view shows it (compare_clock.h): B's
// server clock plays with A's (at A's speed times the time scale, within the server's range) and
// is sought to B's time whenever it has drifted further than a tolerance, so that the server sends
// the keyframes around the time B's half is drawn at. Pure, thread-safe.
#pragma once

#include <vector>

#include "ts/client/scene_client.h"

namespace ts::viewer {

// The server's range of |speed| (playback.h's StepSpeed keeps to it too).
inline constexpr double kMinFollowSpeed = 0.1, kMaxFollowSpeed = 16;

struct FollowInput {
  client::PlaybackState b;  // B's clock as last told
  double b_now_s = 0;       // B's clock now
  bool a_playing = false;
  double a_speed = 1;
  double t_b_s = 0;      // where B's half is drawn (in B's record)
  bool b_inside = true;  // A's time maps into B's record (outside: B holds, paused)
  double time_scale = 1;
  double tolerance_s = 0.5;  // drift allowed before a seek
};

// The commands that bring B's clock to the input's (none when it is there): pause or play, the
// speed, a seek.
std::vector<client::PlaybackCommand> FollowCommands(const FollowInput& in);

// Half the mean spacing of B's keyframe times, at least 0.1 s: drift under it keeps the same pair.
double FollowTolerance(const std::vector<double>& keyframe_times_s);

}  // namespace ts::viewer
