// The vocabulary's wire mapping (vocabulary.h <-> tunnelsight.proto), written once for the client
// library and the server. Pure functions.
#pragma once

#include <optional>

#include "ts/proto/vocabulary.h"
#include "tunnelsight.pb.h"

namespace ts::proto {

namespace v1 = ::tunnelsight::v1;

v1::Encoding ToProto(Encoding encoding);
// None for a number tunnelsight.proto does not define.
std::optional<Encoding> FromProto(v1::Encoding encoding);

v1::Follow ToProto(Follow follow);
// FOLLOW_UNSPECIFIED reads as kClockAndCamera; none for a number tunnelsight.proto does not define.
std::optional<Follow> FromProto(v1::Follow follow);

v1::Vec3 ToProto(const std::array<double, 3>& v);
std::array<double, 3> FromProto(const v1::Vec3& v);

// Field by field; a receiver that must refuse a bad camera checks the result itself.
v1::CameraPose ToProto(const CameraPose& camera);
CameraPose FromProto(const v1::CameraPose& camera);

v1::PlaybackState ToProto(const PlaybackState& state);
PlaybackState FromProto(const v1::PlaybackState& state);

}  // namespace ts::proto
