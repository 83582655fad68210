#include "ts/proto/vocabulary_wire.h"

namespace ts::proto {

v1::Encoding ToProto(Encoding encoding) {
  switch (encoding) {
    case Encoding::kFloat32:
      return v1::ENCODING_FLOAT32;
    case Encoding::kQuant16:
      return v1::ENCODING_QUANT16;
    case Encoding::kQuant8:
      return v1::ENCODING_QUANT8;
  }
  return v1::ENCODING_FLOAT32;
}

std::optional<Encoding> FromProto(v1::Encoding encoding) {
  switch (encoding) {
    case v1::ENCODING_FLOAT32:
      return Encoding::kFloat32;
    case v1::ENCODING_QUANT16:
      return Encoding::kQuant16;
    case v1::ENCODING_QUANT8:
      return Encoding::kQuant8;
    default:
      return std::nullopt;
  }
}

v1::Follow ToProto(Follow follow) {
  switch (follow) {
    case Follow::kClockAndCamera:
      return v1::FOLLOW_CLOCK_AND_CAMERA;
    case Follow::kClock:
      return v1::FOLLOW_CLOCK;
    case Follow::kDetached:
      return v1::DETACHED;
  }
  return v1::FOLLOW_CLOCK_AND_CAMERA;
}

std::optional<Follow> FromProto(v1::Follow follow) {
  switch (follow) {
    case v1::FOLLOW_UNSPECIFIED:
    case v1::FOLLOW_CLOCK_AND_CAMERA:
      return Follow::kClockAndCamera;
    case v1::FOLLOW_CLOCK:
      return Follow::kClock;
    case v1::DETACHED:
      return Follow::kDetached;
    default:
      return std::nullopt;
  }
}

}  // namespace ts::proto
