// Conversion between the client library's plain structs (ts/client/client.h, scene_client.h) and the wire
// messages. Internal to ts_client. Pure functions, thread-safe.
#pragma once

#include <vector>

#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/proto/vocabulary_wire.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::client {

namespace v1 = ::tunnelsight::v1;

// kInvalidArgument when only one corner of the region is given.
Result<v1::GetFrameRequest> ToProto(const FrameRequest& request);

std::vector<ExperimentEntry> FromProto(const v1::ListExperimentsReply& reply);
ExperimentMetadata FromProto(const v1::GetMetadataReply& reply);
// kInternal when the grid or a field's byte count is inconsistent (a server bug).
Result<Frame> FromProto(const v1::GetFrameReply& reply);

v1::ProbeRequest ToProto(const ProbeRequest& request);
v1::VisibilityRequest ToProto(const VisibilityRequest& request);
v1::DoseRequest ToProto(const DoseRequest& request);
v1::SweepRequest ToProto(const SweepRequest& request);

ProbeResult FromProto(const v1::ProbeReply& reply);
VisibilityResult FromProto(const v1::VisibilityReply& reply);
DoseResult FromProto(const v1::DoseReply& reply);
SweepResult FromProto(const v1::SweepReply& reply);
SensorSeries FromProto(const v1::SensorSeriesReply& reply);
ServerStatus FromProto(const v1::ServerStatusReply& reply);
ImportResult FromProto(const v1::ImportReply& reply);

v1::CreateLiveRequest ToProto(const CreateLiveRequest& request);
v1::AppendRowsRequest ToProto(const AppendRowsRequest& request);
CreateLiveResult FromProto(const v1::CreateLiveReply& reply);
AppendRowsResult FromProto(const v1::AppendRowsReply& reply);
CloseLiveResult FromProto(const v1::CloseLiveReply& reply);

v1::HistoryRequest ToProto(const HistoryRequest& request);
v1::FrontRequest ToProto(const FrontRequest& request);
v1::CompareRequest ToProto(const CompareRequest& request);
v1::DifferenceRequest ToProto(const DifferenceRequest& request);
HistoryResult FromProto(const v1::HistoryReply& reply);
FrontResult FromProto(const v1::FrontReply& reply);
CompareResult FromProto(const v1::CompareReply& reply);
DifferenceResult FromProto(const v1::DifferenceReply& reply);

// Scenes and sessions (the streaming client, scene_client.cpp).
using proto::FromProto;  // Encoding, Follow, Vec3, CameraPose, PlaybackState (ts/proto/vocabulary_wire.h)
using proto::ToProto;
// kInvalidArgument when the spec has both a box and a plane.
Result<v1::SceneSpec> ToProto(const SceneSpec& spec);
// Sets the one field of `request` that `command` stands for.
void SetPlaybackCommand(const PlaybackCommand& command, v1::PlaybackRequest& request);
Grid FromProto(const v1::Grid& grid);
SessionState FromProto(const v1::SessionState& state);
// kInternal when a field's bytes do not match the grid or its encoding is unknown (a server bug).
Result<Keyframe> FromProto(const v1::Keyframe& keyframe);

}  // namespace ts::client
