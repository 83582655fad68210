#include "ts/service/analysis_requests.h"

#include <algorithm>
#include <cmath>

#include "analysis_checks.h"
#include "request_fields.h"
#include "ts/core/analysis.h"
#include "ts/core/queries.h"
#include "ts/core/query_checks.h"
#include "ts/proto/envelope.h"
#include "ts/service/convert_queries.h"
#include "ts/service/metadata.h"
#include "ts/service/query_handlers.h"
#include "ts/service/query_limits.h"

namespace ts::service {
namespace {

namespace v1 = ::tunnelsight::v1;

// The eye height a person's visibility and dose are taken at (full scale), and the default height
// of a smoke front's line: under the ceiling.
constexpr double kEyeHeightM = 1.8;
constexpr double kCeilingLineFraction = 0.9;
// FrontRequest.nx 0: a point every quarter of the tunnel height.
constexpr double kDefaultFrontSpacingHeights = 0.25;

v1::Envelope Refuse(const Status& status) { return proto::MakeErrorReply(0, status); }

// Every value of a history or front counted against kMaxAnalysisValues: a standing dose is
// integrated in 1 s sub-steps (analysis.cpp), so it counts those.
Status CheckValues(std::size_t points, const std::vector<double>& times, const std::vector<core::AnalysisField>& fields) {
  // In doubles: a span of 1e300 s has few times but a standing dose of as many sub-steps.
  double per_point = 0;
  for (const auto& f : fields) {
    const double n = static_cast<double>(times.size());
    per_point += f.fed() ? std::max(n, times.back() - times.front() + 1) : n;
  }
  const double n = static_cast<double>(points) * per_point;
  if (n > static_cast<double>(kMaxAnalysisValues)) {
    return Status::ResourceExhausted(Short(n) + " values (points x times x fields; a standing dose counts its 1 s "
                                                "sub-steps) exceed the limit of " + std::to_string(kMaxAnalysisValues),
                                     "times.every_s");
  }
  return Status::Ok();
}

}  // namespace

Result<std::vector<double>> SpanTimes(const v1::TimeSpan& span, const core::Experiment& experiment,
                                      std::size_t max_times) {
  const core::Range record = core::RecordSpan(experiment);
  const double from = span.has_from_s() ? span.from_s() : record.min;
  const double to = span.has_to_s() ? span.to_s() : record.max;
  TS_RETURN_IF_ERROR(core::CheckTime(from, "times.from_s"));
  TS_RETURN_IF_ERROR(core::CheckTime(to, "times.to_s"));
  if (to < from) return Status::InvalidArgument("times.to_s must not be before times.from_s", "times.to_s");
  const double every = span.every_s();
  if (!std::isfinite(every) || every < 0) {
    return Status::InvalidArgument(
        "times.every_s must be 0 (the experiment's own sample times) or a positive number of seconds", "times.every_s");
  }
  std::vector<double> times;
  if (every == 0) {
    for (double t : KeyframeTimes(experiment))
      if (t >= from && t <= to) times.push_back(t);
    if (times.empty()) times.push_back(from);
  } else {
    const double steps = std::floor((to - from) / every * (1 + 1e-12));
    if (steps + 1 > static_cast<double>(max_times))
      return TooMany(static_cast<std::size_t>(std::min(steps + 1, 1e18)), max_times, "times", "times.every_s");
    for (std::size_t i = 0; i <= static_cast<std::size_t>(steps); ++i)
      times.push_back(from + every * static_cast<double>(i));
  }
  if (times.size() > max_times) return TooMany(times.size(), max_times, "times", "times.every_s");
  return times;
}

v1::Envelope AnswerHistory(const v1::HistoryRequest& request, const ModelLookup& lookup) {
  auto entry = ModelOf(lookup, request.experiment(), request.method(), "experiment");
  if (!entry.ok()) return Refuse(entry.status());
  const core::FieldModel& model = (*entry)->model;
  const core::Experiment& experiment = *(*entry)->experiment;
  auto fields = AnalysisFields(request.fields(), "fields");
  if (!fields.ok()) return Refuse(fields.status());
  auto points = AnalysisPoints(request.points(), experiment.info.tunnel, "points");
  if (!points.ok()) return Refuse(points.status());
  auto times = SpanTimes(request.times(), experiment, kMaxAnalysisTimes);
  if (!times.ok()) return Refuse(times.status());
  auto dose = DoseOptionsOf(request.mode(), request.activity());
  if (!dose.ok()) return Refuse(dose.status());
  if (Status st = CheckValues(points->size(), *times, *fields); !st.ok()) return Refuse(st);
  auto histories = core::PointHistories(model, *fields, *points, *times, *dose);
  if (!histories.ok()) return Refuse(FromCoreError(histories.status(), ""));
  v1::Envelope reply;
  v1::HistoryReply* out = reply.mutable_history_reply();
  out->mutable_times_s()->Assign(times->begin(), times->end());
  for (std::size_t f = 0; f < fields->size(); ++f) {
    v1::HistoryField* field = out->add_fields();
    field->set_name(std::string((*fields)[f].name()));
    field->set_unit(std::string((*fields)[f].unit()));
    field->mutable_values()->Assign((*histories)[f].begin(), (*histories)[f].end());
  }
  return reply;
}

v1::Envelope AnswerFront(const v1::FrontRequest& request, const ModelLookup& lookup) {
  auto entry = ModelOf(lookup, request.experiment(), request.method(), "experiment");
  if (!entry.ok()) return Refuse(entry.status());
  const core::FieldModel& model = (*entry)->model;
  const core::Experiment& experiment = *(*entry)->experiment;
  const core::Tunnel& tunnel = experiment.info.tunnel;
  core::FrontQuery q;
  auto field = core::ParseAnalysisField(request.field(), "field");
  if (!field.ok()) return Refuse(field.status());
  q.field = *field;
  if (!std::isfinite(request.level()))
    return Refuse(Status::InvalidArgument("level must be a finite number in the field's unit", "level"));
  q.level = request.level();
  q.y_m = request.has_y_m() ? request.y_m() : 0.0;
  const bool at_eye = q.field.fed() || q.field.field == core::Field::kVisibility;
  const double eye = std::min(kEyeHeightM / core::ScalingOf(experiment.info).length, tunnel.height_m);
  q.z_m = request.has_z_m() ? request.z_m() : at_eye ? eye : kCeilingLineFraction * tunnel.height_m;
  if (!(std::abs(q.y_m) <= tunnel.width_m / 2))
    return Refuse(
        Status::InvalidArgument("y_m must lie across the tunnel, within +-" + Short(tunnel.width_m / 2) + " m", "y_m"));
  if (!(q.z_m >= 0 && q.z_m <= tunnel.height_m))
    return Refuse(Status::InvalidArgument(
        "z_m must lie between the road and the ceiling, 0 .. " + Short(tunnel.height_m) + " m", "z_m"));
  std::size_t nx = static_cast<std::size_t>(std::max(0, request.nx()));
  if (request.nx() == 0) {
    const double n = std::ceil(tunnel.length_m / (kDefaultFrontSpacingHeights * tunnel.height_m)) + 1;
    nx = static_cast<std::size_t>(std::clamp(n, 2.0, static_cast<double>(kMaxFrontPoints)));
  } else if (request.nx() < 2) {
    return Refuse(Status::InvalidArgument("nx must be 0 (the default spacing) or at least 2 points", "nx"));
  } else if (nx > kMaxFrontPoints) {
    return Refuse(TooMany(nx, kMaxFrontPoints, "points", "nx"));
  }
  for (std::size_t i = 0; i < nx; ++i)
    q.x_m.push_back(tunnel.length_m * static_cast<double>(i) / static_cast<double>(nx - 1));
  auto times = SpanTimes(request.times(), experiment, kMaxAnalysisTimes);
  if (!times.ok()) return Refuse(times.status());
  q.times_s = *times;
  auto dose = DoseOptionsOf(request.mode(), request.activity());
  if (!dose.ok()) return Refuse(dose.status());
  q.dose = *dose;
  if (Status st = CheckValues(nx, q.times_s, {q.field}); !st.ok()) return Refuse(st);
  auto result = core::QueryFront(model, q);
  if (!result.ok()) return Refuse(FromCoreError(result.status(), ""));
  v1::Envelope reply;
  v1::FrontReply* out = reply.mutable_front_reply();
  out->set_field(std::string(q.field.name()));
  out->set_unit(std::string(q.field.unit()));
  out->set_level(q.level);
  out->set_y_m(q.y_m);
  out->set_z_m(q.z_m);
  out->set_fire_x_m(experiment.info.fire.base_centre.x);
  out->set_downstream(experiment.info.ventilation.direction == "-x" ? "-x" : "+x");
  out->mutable_x_m()->Assign(q.x_m.begin(), q.x_m.end());
  out->mutable_times_s()->Assign(q.times_s.begin(), q.times_s.end());
  out->mutable_values()->Assign(result->line.values.begin(), result->line.values.end());
  for (const core::FrontAtTime& f : result->front.fronts) {
    v1::FrontAtTime* at = out->add_fronts();
    at->set_time_s(f.time_s);
    if (f.upstream_x_m) at->set_upstream_x_m(*f.upstream_x_m);
    if (f.downstream_x_m) at->set_downstream_x_m(*f.downstream_x_m);
  }
  for (const core::FrontArrival& a : result->front.arrivals) {
    v1::FrontArrival* arrival = out->add_arrivals();
    arrival->set_x_m(a.x_m);
    if (a.time_s) arrival->set_time_s(*a.time_s);
  }
  if (result->front.upstream_speed_m_s) out->set_upstream_speed_m_s(*result->front.upstream_speed_m_s);
  if (result->front.downstream_speed_m_s) out->set_downstream_speed_m_s(*result->front.downstream_speed_m_s);
  return reply;
}

}  // namespace ts::service
