// Conversion between the stream's domain values (playback clocks, grids, session states, cameras,
// playback actions) and their tunnelsight.v1 messages. Requests are checked here, at the edge;
// errors name the request field. Pure functions, thread-safe.
#pragma once

#include "ts/core/grid.h"
#include "ts/proto/vocabulary_wire.h"
#include "ts/status.h"
#include "ts/stream/playback_clock.h"
#include "ts/stream/session_hub.h"
#include "tunnelsight.pb.h"

namespace ts::stream {

namespace v1 = ::tunnelsight::v1;

v1::Grid ToProto(const core::GridSpec& grid);
v1::SessionState ToProto(const SessionSnapshot& state);
using proto::ToProto;  // Encoding, Follow, CameraPose, PlaybackState (ts/proto/vocabulary_wire.h)

// FOLLOW_UNSPECIFIED reads as FOLLOW_CLOCK_AND_CAMERA; an unknown number is kInvalidArgument "follow".
Result<Follow> FollowOf(v1::Follow follow);
// A usable camera: finite, eye != look_at, up non-zero and not parallel to the view, fov in (0, 180).
// kInvalidArgument "camera" otherwise.
Result<CameraPose> CameraOf(const v1::CameraPose& camera);
// The request's action; kInvalidArgument "action" when it carries none.
Result<PlaybackAction> ActionOf(const v1::PlaybackRequest& request);

}  // namespace ts::stream
