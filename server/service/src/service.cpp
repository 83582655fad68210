#include "ts/service/service.h"

#include "ts/proto/envelope.h"
#include "ts/service/convert.h"

namespace ts::service {
namespace {

v1::Envelope Error(const RequestError& e) { return proto::MakeErrorReply(0, e.status, e.field); }

}  // namespace

Service::Service(const store::ExperimentStore& store, ServiceOptions options)
    : store_(store), options_(options), cache_(store) {}

v1::Envelope Service::Handle(const v1::Envelope& request) {
  v1::Envelope reply;
  try {
    reply = Dispatch(request);
  } catch (const std::exception& e) {
    reply = proto::MakeErrorReply(0, Status::Internal(std::string("the service failed: ") + e.what()));
  } catch (...) {
    reply = proto::MakeErrorReply(0, Status::Internal("the service failed"));
  }
  reply.set_request_id(request.request_id());
  return reply;
}

v1::Envelope Service::Dispatch(const v1::Envelope& request) {
  // Looks up the experiment a request names; the error already phrased for the client.
  auto experiment = [this](const std::string& name) -> Checked<ExperimentCache::Entry> {
    if (name.empty()) return RequestError{Status::InvalidArgument("the request names no experiment"), "experiment"};
    auto entry = cache_.Get(name);
    if (entry.ok()) return std::move(entry).value();
    if (entry.status().code() == StatusCode::kNotFound) {
      return RequestError{Status::NotFound("no experiment named '" + name + "'"), "experiment"};
    }
    return RequestError{entry.status(), "experiment"};
  };

  v1::Envelope reply;
  switch (request.body_case()) {
    case v1::Envelope::kListExperimentsRequest: {
      auto list = store_.List();
      if (!list.ok()) return proto::MakeErrorReply(0, list.status());
      auto* out = reply.mutable_list_experiments_reply();
      for (const auto& summary : *list) *out->add_experiments() = ToProto(summary);
      return reply;
    }
    case v1::Envelope::kGetMetadataRequest: {
      auto entry = experiment(request.get_metadata_request().experiment());
      if (auto* e = std::get_if<RequestError>(&entry)) return Error(*e);
      *reply.mutable_get_metadata_reply() = ToMetadataReply(*std::get<ExperimentCache::Entry>(entry));
      return reply;
    }
    case v1::Envelope::kGetFrameRequest: {
      const v1::GetFrameRequest& frame_request = request.get_frame_request();
      auto entry = experiment(frame_request.experiment());
      if (auto* e = std::get_if<RequestError>(&entry)) return Error(*e);
      const core::Experiment& exp = *std::get<ExperimentCache::Entry>(entry);
      auto spec = ToFrameSpec(frame_request, exp.info.tunnel, options_.max_cells);
      if (auto* e = std::get_if<RequestError>(&spec)) return Error(*e);
      auto frame = BuildFrame(exp, std::get<FrameSpec>(spec));
      if (!frame.ok()) return proto::MakeErrorReply(0, frame.status(), "fields");
      *reply.mutable_get_frame_reply() = ToFrameReply(*frame);
      return reply;
    }
    case v1::Envelope::kHello:
      return proto::MakeErrorReply(0, Status::InvalidArgument("hello is only valid as a connection's first message"),
                                   "hello");
    case v1::Envelope::BODY_NOT_SET:
      return proto::MakeErrorReply(0, Status::InvalidArgument("the envelope carries no request"), "body");
    default:
      return proto::MakeErrorReply(
          0, Status::InvalidArgument("'" + std::string(proto::KindName(request)) + "' is a reply, not a request"),
          "body");
  }
}

}  // namespace ts::service
