#include "ts/service/service.h"

#include "live_book.h"
#include "live_requests.h"
#include "ts/metrics/process.h"
#include "ts/proto/envelope.h"
#include "ts/service/analysis_requests.h"
#include "ts/service/convert.h"
#include "ts/service/convert_queries.h"
#include "writes.h"

namespace ts::service {
namespace {

v1::Envelope Error(const Status& e) { return proto::MakeErrorReply(0, e); }

// Answers a checked `spec` (or its error): `run` on the experiment's model for the spec's method,
// the answer put into the reply by `set`.
template <typename Spec, typename Out>
v1::Envelope RunQuery(const ExperimentCache::Entry& experiment, FieldModelCache& models, Result<Spec> spec,
                      core::InterpolationMethod (*method_of)(const Spec&),
                      Result<Out> (*run)(const core::FieldModel&, const Spec&),
                      const std::function<void(const Spec&, const Out&, v1::Envelope&)>& set) {
  if (!spec.ok()) return Error(spec.status());
  const Spec& checked = spec.value();
  auto model = models.Get(experiment, method_of(checked));
  if (!model.ok()) return proto::MakeErrorReply(0, model.status(), "experiment");  // its [derivation] table
  auto answer = run((*model)->model, checked);
  if (!answer.ok()) return Error(answer.status());
  v1::Envelope reply;
  set(checked, answer.value(), reply);
  return reply;
}

core::InterpolationMethod ProbeMethod(const ProbeSpec& s) { return s.method; }
core::InterpolationMethod VisibilityMethod(const VisibilitySpec& s) { return s.method; }
core::InterpolationMethod DoseMethod(const DoseSpec& s) { return s.method; }
core::InterpolationMethod SweepMethod(const SweepSpec& s) { return s.walk.method; }

}  // namespace

const char* const ServiceOptions::kDefaultServerVersion = "tunnelsight-server/" TS_VERSION;

Service::Service(store::ExperimentStore& store, ServiceOptions options)
    : store_(store), options_(std::move(options)), cache_(store) {
  live_ = std::make_unique<LiveBook>(store_, cache_, models_, options_.live_publish_interval, options_.live_published);
  // An import that replaces a live experiment, or a delete of one, ends its recording.
  auto changed = [this](const std::string& name) {
    live_->Forget(name);
    if (options_.experiment_changed) options_.experiment_changed(name);
  };
  writes_ = std::make_unique<Writes>(
      store_, cache_, models_,
      WriteOptions{options_.upload_parent, options_.upload_limits, options_.upload_clock, std::move(changed)});
  CountExperiments();
}

Service::~Service() = default;

UploadStore* Service::uploads() { return writes_->uploads(); }

bool Service::IsLive(std::string_view name) const { return live_->IsLive(name); }

v1::Envelope Service::Handle(const v1::Envelope& request, const RequestContext& context) {
  ++requests_;
  v1::Envelope reply;
  try {
    reply = Dispatch(request, context);
  } catch (const std::exception& e) {
    reply = proto::MakeErrorReply(0, Status::Internal(std::string("the service failed: ") + e.what()));
  } catch (...) {
    reply = proto::MakeErrorReply(0, Status::Internal("the service failed"));
  }
  // Counted again after a write that may change the list, so that StatusSnapshot, which asks no
  // store, stays current.
  const auto body = request.body_case();
  if (!reply.has_error() && (body == v1::Envelope::kImportRequest || body == v1::Envelope::kDeleteRequest ||
                             body == v1::Envelope::kCreateLiveRequest)) {
    CountExperiments();
  }
  reply.set_request_id(request.request_id());
  return reply;
}

v1::Envelope Service::Dispatch(const v1::Envelope& request, const RequestContext& context) {
  // Before anything else, so that a refused request changes nothing and learns nothing.
  if (const auth::Action action = ActionOf(request); !auth::Allows(context.role, auth::NeededRole(action))) {
    return proto::MakeErrorReply(0, auth::Refusal(action, context.role), "token");
  }

  // Looks up the experiment a request names; the error already phrased for the client.
  auto experiment = [this](const std::string& name) -> Result<ExperimentCache::Entry> {
    if (name.empty()) return Status::InvalidArgument("the request names no experiment", "experiment");
    auto entry = cache_.Get(name);
    if (entry.ok()) return std::move(entry).value();
    if (entry.status().code() == StatusCode::kNotFound) {
      return Status::NotFound("no experiment named '" + name + "'", "experiment");
    }
    return entry.status().WithField("experiment");
  };

  v1::Envelope reply;
  switch (request.body_case()) {
    case v1::Envelope::kListExperimentsRequest: {
      auto list = store_.List();
      if (!list.ok()) return proto::MakeErrorReply(0, list.status());
      experiments_ = list->size();
      auto* out = reply.mutable_list_experiments_reply();
      for (const auto& summary : *list) *out->add_experiments() = ToProto(summary);
      return reply;
    }
    case v1::Envelope::kGetMetadataRequest: {
      auto entry = experiment(request.get_metadata_request().experiment());
      if (!entry.ok()) return Error(entry.status());
      return MetadataReply(entry.value());
    }
    case v1::Envelope::kGetFrameRequest: {
      const v1::GetFrameRequest& frame_request = request.get_frame_request();
      auto entry = experiment(frame_request.experiment());
      if (!entry.ok()) return Error(entry.status());
      const core::Experiment& exp = *entry.value();
      auto spec = ToFrameSpec(frame_request, exp.info.tunnel, options_.max_cells);
      if (!spec.ok()) return Error(spec.status());
      // The scenes' path: the experiment's model for the default method.
      auto model = models_.Get(entry.value(), core::kDefaultInterpolationMethod);
      if (!model.ok()) return proto::MakeErrorReply(0, model.status(), "experiment");  // its [derivation] table
      auto frame = BuildFrame((*model)->model, spec.value());
      if (!frame.ok()) {
        const Status e = FromCoreError(frame.status(), "fields");
        return proto::MakeErrorReply(0, e);
      }
      *reply.mutable_get_frame_reply() = ToFrameReply(*frame);
      return reply;
    }
    case v1::Envelope::kProbeRequest:
    case v1::Envelope::kVisibilityRequest:
    case v1::Envelope::kDoseRequest:
    case v1::Envelope::kSweepRequest:
    case v1::Envelope::kSensorSeriesRequest: {
      auto entry = experiment(proto::ExperimentOf(request));
      if (!entry.ok()) return Error(entry.status());
      v1::Envelope answer = Query(request, entry.value());
      if (live_->IsLive(entry.value()->info.name)) {
        // The answer is on the data so far: it says up to which time.
        v1::DataExtent extent = ExtentOf(*entry.value());
        extent.set_reaches_s(LatestTimeAsked(request, answer));
        if (answer.has_probe_reply()) *answer.mutable_probe_reply()->mutable_data() = extent;
        if (answer.has_visibility_reply()) *answer.mutable_visibility_reply()->mutable_data() = extent;
        if (answer.has_dose_reply()) *answer.mutable_dose_reply()->mutable_data() = extent;
        if (answer.has_sweep_reply()) *answer.mutable_sweep_reply()->mutable_data() = extent;
      }
      return answer;
    }
    case v1::Envelope::kHistoryRequest:
      return AnswerHistory(request.history_request(), Models());
    case v1::Envelope::kFrontRequest:
      return AnswerFront(request.front_request(), Models());
    case v1::Envelope::kCompareRequest:
      return AnswerCompare(request.compare_request(), Models());
    case v1::Envelope::kDifferenceRequest:
      return AnswerDifference(request.difference_request(), Models());
    case v1::Envelope::kServerStatusRequest:
      return StatusReply();
    case v1::Envelope::kBeginUploadRequest:
      return writes_->BeginUpload(request.begin_upload_request(), context);
    case v1::Envelope::kUploadChunkRequest:
      return writes_->UploadChunk(request.upload_chunk_request(), context);
    case v1::Envelope::kImportRequest:
      return writes_->Import(request.import_request(), context);
    case v1::Envelope::kDeleteRequest:
      return writes_->Delete(request.delete_request());
    case v1::Envelope::kCreateLiveRequest:
      return AnswerCreateLive(request.create_live_request(), store_, options_.upload_parent, *live_);
    case v1::Envelope::kAppendRowsRequest:
      return AnswerAppendRows(request.append_rows_request(), *live_);
    case v1::Envelope::kCloseLiveRequest:
      return AnswerCloseLive(request.close_live_request(), *live_);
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

v1::Envelope Service::Query(const v1::Envelope& request, const ExperimentCache::Entry& entry) {
  const core::Experiment& e = *entry;
  switch (request.body_case()) {
    case v1::Envelope::kProbeRequest:
      return RunQuery<ProbeSpec, ProbeAnswer>(entry, models_, ToProbeSpec(request.probe_request(), e), ProbeMethod,
                                              RunProbe, [](const ProbeSpec& s, const ProbeAnswer& a, v1::Envelope& r) {
                                                *r.mutable_probe_reply() = ToProbeReply(s, a);
                                              });
    case v1::Envelope::kVisibilityRequest:
      return RunQuery<VisibilitySpec, core::VisibilityAnswer>(
          entry, models_, ToVisibilitySpec(request.visibility_request(), e), VisibilityMethod, RunVisibility,
          [](const VisibilitySpec&, const core::VisibilityAnswer& a, v1::Envelope& r) {
            *r.mutable_visibility_reply() = ToVisibilityReply(a);
          });
    case v1::Envelope::kDoseRequest:
      return RunQuery<DoseSpec, core::DoseAnswer>(entry, models_, ToDoseSpec(request.dose_request(), e), DoseMethod,
                                                  RunDose,
                                                  [](const DoseSpec&, const core::DoseAnswer& a, v1::Envelope& r) {
                                                    *r.mutable_dose_reply() = ToDoseReply(a);
                                                  });
    case v1::Envelope::kSweepRequest:
      return RunQuery<SweepSpec, core::SweepAnswer>(entry, models_, ToSweepSpec(request.sweep_request(), e, options_.max_sweep_steps),
                                                    SweepMethod, RunSweep,
                                                    [](const SweepSpec&, const core::SweepAnswer& a, v1::Envelope& r) {
                                                      *r.mutable_sweep_reply() = ToSweepReply(a);
                                                    });
    default: {
      auto sensor = FindSensor(e, request.sensor_series_request().sensor_id());
      if (!sensor.ok()) return Error(sensor.status());
      v1::Envelope reply;
      *reply.mutable_sensor_series_reply() = ToSensorSeriesReply(*sensor.value());
      return reply;
    }
  }
}

ModelLookup Service::Models() {
  return [this](const std::string& name, core::InterpolationMethod method,
                const std::string& field) -> Result<FieldModelCache::Entry> {
    if (name.empty()) return Status::InvalidArgument("the request names no " + field, field);
    auto entry = cache_.Get(name);
    if (!entry.ok()) {
      if (entry.status().code() == StatusCode::kNotFound)
        return Status::NotFound("no experiment named '" + name + "'", field);
      return entry.status().WithField(field);
    }
    auto model = models_.Get(*entry, method);
    if (!model.ok()) return model.status().WithField(field);  // its [derivation] table
    return *model;
  };
}

v1::Envelope Service::MetadataReply(const ExperimentCache::Entry& found) {
  // The calibration comes with the model of the default method (built here if no query has yet).
  auto model = models_.Get(found, core::kDefaultInterpolationMethod);
  if (!model.ok()) return proto::MakeErrorReply(0, model.status(), "experiment");  // its [derivation] table
  v1::Envelope reply;
  *reply.mutable_get_metadata_reply() = ToMetadataReply(*found, &(*model)->model.calibration());
  if (live_->IsLive(found->info.name)) {
    auto live = store_.Live(found->info.name);
    if (!live.ok()) return proto::MakeErrorReply(0, live.status(), "experiment");
    // What the store has acknowledged (a feeder resumes from it), which the copy may trail briefly.
    auto* out = reply.mutable_get_metadata_reply()->mutable_live();
    out->set_live(true);
    out->set_late_window_s(live->late_window_s);
    out->set_readings_until_s(live->readings.until_s);
    out->set_readings_rows(live->readings.rows);
    out->set_signals_until_s(live->signals.until_s);
    out->set_signals_rows(live->signals.rows);
    for (const core::Signal& s : found->signals) out->add_signals(s.name);
  }
  return reply;
}

void Service::CountExperiments() {
  if (auto list = store_.List(); list.ok()) experiments_ = list->size();
}

metrics::Snapshot Service::StatusSnapshot() const {
  metrics::Snapshot s;
  s.version = options_.server_version;
  s.uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (options_.connections) s.connections = options_.connections();
  s.experiments = experiments_.load();
  s.live_experiments = live_->LiveCount();
  s.requests_served = requests_.load();
  s.resident_bytes = metrics::ResidentBytes();
  if (const auto& registry = options_.request_metrics) {
    s.requests = registry->Requests();
    s.latencies = registry->Latencies();
  }
  return s;
}

v1::Envelope Service::StatusReply() {
  // The store is asked here (on a worker), so that the reply's count is the store's now.
  auto list = store_.List();
  if (!list.ok()) return proto::MakeErrorReply(0, list.status());
  experiments_ = list->size();
  v1::Envelope reply;
  *reply.mutable_server_status_reply() = ToServerStatusReply(StatusSnapshot());
  return reply;
}

}  // namespace ts::service
