// Playback time and the keyframes it needs (seed Algorithm 1): the viewer keeps the two keyframes
// around the playback time and the GPU interpolates between them every frame. The clock itself is
// the server's (SceneStream); these are the pure helpers around it. No I/O, no state.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "ts/client/scene_client.h"

namespace ts::viewer {

// The keyframes around a time, and where the time lies between them: the protocol's own bracket
// (ts/proto/playback_time.h), the pair the server's scheduler sends first.
using KeyframePair = client::KeyframePair;
using client::BracketKeyframes;
using client::MixBetween;

// The speed one step faster (steps > 0) or slower (steps < 0) than `speed`, by doublings, within
// the server's range: |speed| from 0.1 to 16, negative rewinds. Slowing down through 0.1 does not
// cross to rewinding (that is the rewind button's job).
double StepSpeed(double speed, int steps);

}  // namespace ts::viewer
