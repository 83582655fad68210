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

}  // namespace ts::proto
