#include "ts/proto/envelope.h"

namespace ts::proto {

v1::ErrorCode ToErrorCode(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return v1::ERROR_CODE_UNSPECIFIED;
    case StatusCode::kInvalidArgument:
      return v1::ERROR_CODE_INVALID_ARGUMENT;
    case StatusCode::kNotFound:
      return v1::ERROR_CODE_NOT_FOUND;
    case StatusCode::kAlreadyExists:
      return v1::ERROR_CODE_ALREADY_EXISTS;
    case StatusCode::kPermissionDenied:
      return v1::ERROR_CODE_PERMISSION_DENIED;
    case StatusCode::kResourceExhausted:
      return v1::ERROR_CODE_RESOURCE_EXHAUSTED;
    case StatusCode::kUnavailable:
      return v1::ERROR_CODE_UNAVAILABLE;
    case StatusCode::kIoError:
      return v1::ERROR_CODE_IO_ERROR;
    case StatusCode::kInternal:
      return v1::ERROR_CODE_INTERNAL;
  }
  return v1::ERROR_CODE_INTERNAL;
}

StatusCode FromErrorCode(v1::ErrorCode code) {
  switch (code) {
    case v1::ERROR_CODE_INVALID_ARGUMENT:
      return StatusCode::kInvalidArgument;
    case v1::ERROR_CODE_NOT_FOUND:
      return StatusCode::kNotFound;
    case v1::ERROR_CODE_ALREADY_EXISTS:
      return StatusCode::kAlreadyExists;
    case v1::ERROR_CODE_PERMISSION_DENIED:
      return StatusCode::kPermissionDenied;
    case v1::ERROR_CODE_RESOURCE_EXHAUSTED:
      return StatusCode::kResourceExhausted;
    case v1::ERROR_CODE_UNAVAILABLE:
      return StatusCode::kUnavailable;
    case v1::ERROR_CODE_IO_ERROR:
      return StatusCode::kIoError;
    default:
      return StatusCode::kInternal;
  }
}

std::string_view ErrorCodeName(v1::ErrorCode code) {
  switch (code) {
    case v1::ERROR_CODE_INVALID_ARGUMENT:
      return "invalid_argument";
    case v1::ERROR_CODE_NOT_FOUND:
      return "not_found";
    case v1::ERROR_CODE_ALREADY_EXISTS:
      return "already_exists";
    case v1::ERROR_CODE_PERMISSION_DENIED:
      return "permission_denied";
    case v1::ERROR_CODE_RESOURCE_EXHAUSTED:
      return "resource_exhausted";
    case v1::ERROR_CODE_UNAVAILABLE:
      return "unavailable";
    case v1::ERROR_CODE_IO_ERROR:
      return "io_error";
    case v1::ERROR_CODE_INTERNAL:
      return "internal";
    default:
      return "unspecified";
  }
}

v1::Envelope MakeErrorReply(std::uint64_t request_id, const Status& status, std::string field) {
  v1::Envelope out;
  out.set_request_id(request_id);
  v1::ErrorReply* error = out.mutable_error();
  error->set_code(ToErrorCode(status.ok() ? StatusCode::kInternal : status.code()));
  error->set_message(status.message());
  error->set_field(field.empty() ? status.field() : std::move(field));
  return out;
}

Status StatusFromError(const v1::ErrorReply& error) {
  return Status(FromErrorCode(error.code()), error.message(), error.field());
}

std::string_view KindName(const v1::Envelope& envelope) {
  // The body's field name in tunnelsight.proto, less "_request": one rule for every message, so a
  // new message needs no entry here. Descriptor strings live as long as the program.
  if (envelope.body_case() == v1::Envelope::BODY_NOT_SET) return "empty";
  const auto* field = v1::Envelope::descriptor()->FindFieldByNumber(static_cast<int>(envelope.body_case()));
  if (field == nullptr) return "unknown";
  std::string_view name = field->name();
  constexpr std::string_view kRequest = "_request";
  if (name.size() > kRequest.size() && name.substr(name.size() - kRequest.size()) == kRequest) {
    name.remove_suffix(kRequest.size());
  }
  return name;
}

const std::string& ExperimentOf(const v1::Envelope& envelope) {
  static const std::string kNone;
  switch (envelope.body_case()) {
    case v1::Envelope::kGetMetadataRequest:
      return envelope.get_metadata_request().experiment();
    case v1::Envelope::kGetFrameRequest:
      return envelope.get_frame_request().experiment();
    case v1::Envelope::kProbeRequest:
      return envelope.probe_request().experiment();
    case v1::Envelope::kVisibilityRequest:
      return envelope.visibility_request().experiment();
    case v1::Envelope::kDoseRequest:
      return envelope.dose_request().experiment();
    case v1::Envelope::kSweepRequest:
      return envelope.sweep_request().experiment();
    case v1::Envelope::kSensorSeriesRequest:
      return envelope.sensor_series_request().experiment();
    case v1::Envelope::kHistoryRequest:
      return envelope.history_request().experiment();
    case v1::Envelope::kFrontRequest:
      return envelope.front_request().experiment();
    case v1::Envelope::kCompareRequest:  // A's: the experiment the comparison is of
      return envelope.compare_request().experiment_a();
    case v1::Envelope::kDifferenceRequest:
      return envelope.difference_request().experiment_a();
    case v1::Envelope::kAppendRowsRequest:
      return envelope.append_rows_request().experiment();
    case v1::Envelope::kCloseLiveRequest:
      return envelope.close_live_request().experiment();
    case v1::Envelope::kDeleteRequest:
      return envelope.delete_request().experiment();
    case v1::Envelope::kOpenSceneRequest:
      return envelope.open_scene_request().spec().experiment();
    case v1::Envelope::kUpdateSceneRequest:
      return envelope.update_scene_request().spec().experiment();
    case v1::Envelope::kJoinSessionRequest:
      return envelope.join_session_request().experiment();
    default:
      return kNone;
  }
}

}  // namespace ts::proto
