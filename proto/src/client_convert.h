// Conversion between the client library's plain structs (ts/client/client.h) and the wire messages.
// Internal to ts_client. Pure functions, thread-safe.
#pragma once

#include <vector>

#include "ts/client/client.h"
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

}  // namespace ts::client
