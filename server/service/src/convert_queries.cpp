#include "ts/service/convert_queries.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <utility>

#include "request_fields.h"
#include "ts/core/query_checks.h"
#include "ts/core/query_names.h"
#include "ts/service/metadata.h"
#include "ts/service/query_limits.h"

namespace ts::service {
namespace {

// The band a dose or sweep request asks for (none when band_sigmas is absent).
Status SetBand(bool has, double sigmas, core::DoseQuery& q) {
  if (!has) return Status::Ok();
  TS_RETURN_IF_ERROR(core::CheckBandSigmas(sigmas));
  q.band = true;
  q.band_sigmas = sigmas;
  return Status::Ok();
}

// The validated walk shared by dose and sweep: the route's checks are the core's (query_checks.h),
// the limits the server's (query_limits.h).
Result<DoseSpec> ToWalk(const google::protobuf::RepeatedPtrField<v1::RouteWaypoint>& waypoints,
                        std::optional<double> speed_m_s, const std::string& mode, const std::string& activity,
                        const std::string& rule, const std::string& method, const core::Experiment& experiment) {
  DoseSpec spec;
  core::DoseQuery& q = spec.query;
  const auto n = static_cast<std::size_t>(waypoints.size());
  if (n > kMaxRouteWaypoints) return TooMany(n, kMaxRouteWaypoints, "waypoints", "waypoints");
  q.speed_m_s = speed_m_s;
  q.route.reserve(n);
  for (const v1::RouteWaypoint& w : waypoints)
    q.route.push_back({FromVec(w.position_m()), w.has_time_s() ? std::optional<double>(w.time_s()) : std::nullopt});
  TS_RETURN_IF_ERROR(core::CheckRoute(experiment.info.tunnel, q.route, q.speed_m_s));
  const core::DoseOptions defaults;
  auto m = Choose(mode, core::kDoseModeNames, defaults.mode, "mode");
  if (!m.ok()) return m.status();
  q.dose.mode = *m;
  auto a = Choose(activity, core::kActivityNames, defaults.activity, "activity");
  if (!a.ok()) return a.status();
  q.dose.activity = *a;
  auto r = Choose(rule, core::kDoseRuleNames, core::DoseQuery{}.rule, "rule");
  if (!r.ok()) return r.status();
  q.rule = *r;
  auto interpolation = ToMethod(method);
  if (!interpolation.ok()) return interpolation.status();
  spec.method = *interpolation;
  q.max_steps = kMaxRouteSteps;
  q.start_time_s = core::RecordSpan(experiment).min;
  return spec;
}

}  // namespace

Result<core::InterpolationMethod> ToMethod(const std::string& name) {
  if (name.empty()) return core::kDefaultInterpolationMethod;
  auto method = core::ParseInterpolationMethod(name);
  if (!method.ok()) return method.status().WithField("method");
  return *method;
}

Result<ProbeSpec> ToProbeSpec(const v1::ProbeRequest& request, const core::Experiment& experiment) {
  ProbeSpec spec;
  TS_RETURN_IF_ERROR(core::CheckTime(request.time_s(), "time_s"));
  spec.time_s = request.time_s();
  if (request.fields().empty()) return Status::InvalidArgument("no field requested", "fields");
  for (const std::string& name : request.fields()) {
    auto field = core::ParseField(name);
    if (!field.ok()) return field.status().WithField("fields");
    spec.fields.push_back(*field);
  }
  const auto n = static_cast<std::size_t>(request.points_size());
  if (n == 0) return Status::InvalidArgument("no point given", "points");
  if (n > kMaxProbePoints) return TooMany(n, kMaxProbePoints, "points", "points");
  spec.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3 p = FromVec(request.points(static_cast<int>(i)));
    TS_RETURN_IF_ERROR(core::CheckInside(experiment.info.tunnel, p, core::kPointToleranceM,
                                         "point " + std::to_string(i + 1), "points"));
    spec.points.push_back(p);
  }
  auto method = ToMethod(request.method());
  if (!method.ok()) return method.status();
  spec.method = *method;
  return spec;
}

Result<VisibilitySpec> ToVisibilitySpec(const v1::VisibilityRequest& request, const core::Experiment& experiment) {
  VisibilitySpec spec;
  TS_RETURN_IF_ERROR(core::CheckTime(request.time_s(), "time_s"));
  spec.time_s = request.time_s();
  spec.from = FromVec(request.from_m());
  TS_RETURN_IF_ERROR(
      core::CheckInside(experiment.info.tunnel, spec.from, core::kEyeToleranceM, "from point", "from_m"));
  spec.direction = FromVec(request.direction());
  TS_RETURN_IF_ERROR(core::CheckDirection(spec.direction));
  if (!std::isfinite(request.fixed_step_m()) || request.fixed_step_m() < 0)
    return Status::InvalidArgument("fixed_step_m must be 0 (exact) or a positive number of metres", "fixed_step_m");
  spec.options.fixed_step_m = request.fixed_step_m();
  auto method = ToMethod(request.method());
  if (!method.ok()) return method.status();
  spec.method = *method;
  return spec;
}

Result<DoseSpec> ToDoseSpec(const v1::DoseRequest& request, const core::Experiment& experiment) {
  auto spec =
      ToWalk(request.waypoints(), request.has_speed_m_s() ? std::optional<double>(request.speed_m_s()) : std::nullopt,
             request.mode(), request.activity(), request.rule(), request.method(), experiment);
  if (!spec.ok()) return spec.status();
  TS_RETURN_IF_ERROR(SetBand(request.has_band_sigmas(), request.band_sigmas(), spec->query));
  if (request.has_start_time_s()) {
    TS_RETURN_IF_ERROR(core::CheckTime(request.start_time_s(), "start_time_s"));
    spec->query.start_time_s = request.start_time_s();
  }
  return spec;
}

Result<SweepSpec> ToSweepSpec(const v1::SweepRequest& request, const core::Experiment& experiment,
                              std::size_t max_total_steps) {
  if (!(request.speed_m_s() > 0) || !std::isfinite(request.speed_m_s()))
    return Status::InvalidArgument("speed_m_s must be a positive number of m/s (a sweep walks at a speed)",
                                   "speed_m_s");
  auto walk = ToWalk(request.waypoints(), request.speed_m_s(), request.mode(), request.activity(), request.rule(),
                     request.method(), experiment);
  if (!walk.ok()) return walk.status();
  SweepSpec spec{std::move(walk).value(), request.from_s(), request.to_s(), request.every_s(), max_total_steps};
  TS_RETURN_IF_ERROR(SetBand(request.has_band_sigmas(), request.band_sigmas(), spec.walk.query));
  TS_RETURN_IF_ERROR(core::CheckSweepTimes(spec.from_s, spec.to_s, spec.every_s));
  return spec;
}

v1::ProbeReply ToProbeReply(const ProbeSpec& spec, const ProbeAnswer& answer) {
  const core::PointValues& values = answer.values;
  v1::ProbeReply r;
  r.set_time_s(spec.time_s);
  for (std::size_t f = 0; f < spec.fields.size() && f < values.size(); ++f) {
    v1::ProbeField* out = r.add_fields();
    out->set_name(std::string(core::FieldName(spec.fields[f])));
    out->set_unit(std::string(core::FieldUnit(spec.fields[f])));
    out->mutable_values()->Add(values[f].begin(), values[f].end());
    if (f < answer.sources.size()) out->set_source(std::string(core::FieldSourceName(answer.sources[f])));
  }
  return r;
}

v1::VisibilityReply ToVisibilityReply(const core::VisibilityAnswer& answer) {
  v1::VisibilityReply r;
  r.set_distance_m(answer.ray.distance_m);
  r.set_reason(std::string(core::RayEndName(answer.ray.reason)));
  ToVec(answer.ray.end, r.mutable_end_m());
  r.set_optical_depth(answer.ray.optical_depth);
  r.set_full_scale(answer.scaled_to_full);
  return r;
}

namespace {

void ToProto(const core::DoseTotals& totals, v1::DoseTotals* t) {
  t->set_fed(totals.fed());
  t->set_gas(totals.gas);
  t->set_co2(totals.co2);
  t->set_heat(totals.heat);
  t->set_governing(std::string(core::DoseFactorName(totals.governing())));
}

void SetCrossing(const std::optional<core::DoseCrossing>& c, v1::DoseCrossing* out) {
  out->set_time_s(c->time_s);
  ToVec(c->position, out->mutable_position_m());
}

}  // namespace

v1::DoseReply ToDoseReply(const core::DoseAnswer& answer) {
  const core::RouteDose& d = answer.dose;
  v1::DoseReply r;
  ToProto(d.total, r.mutable_totals());
  if (d.fed_0_3) SetCrossing(d.fed_0_3, r.mutable_fed_0_3());
  if (d.fed_1) SetCrossing(d.fed_1, r.mutable_fed_1());
  if (answer.band) {
    const core::DoseBand& b = *answer.band;
    v1::DoseBand* out = r.mutable_band();
    out->set_sigmas(b.sigmas);
    ToProto(b.low, out->mutable_low());
    ToProto(b.high, out->mutable_high());
    if (b.earliest_fed_0_3) SetCrossing(b.earliest_fed_0_3, out->mutable_earliest_fed_0_3());
    if (b.earliest_fed_1) SetCrossing(b.earliest_fed_1, out->mutable_earliest_fed_1());
    if (b.latest_fed_0_3) SetCrossing(b.latest_fed_0_3, out->mutable_latest_fed_0_3());
    if (b.latest_fed_1) SetCrossing(b.latest_fed_1, out->mutable_latest_fed_1());
  }
  r.set_full_scale_time(answer.full_scale_time);
  r.mutable_steps()->Reserve(static_cast<int>(d.steps.size()));
  for (const core::DoseStep& s : d.steps) {
    v1::DoseStep* out = r.add_steps();
    out->set_time_s(s.at.time_s);
    ToVec(s.at.position, out->mutable_position_m());
    const core::Conditions& c = s.conditions;
    out->set_temperature_c(c.temperature_c);
    out->set_o2_pct(c.o2_pct);
    out->set_co_ppm(c.co_ppm);
    out->set_co2_pct(c.co2_pct);
    out->set_optical_density_per_m(c.optical_density_per_m);
    out->set_visibility_m(c.visibility_m);
    out->set_fed_gas(s.dose.gas);
    out->set_fed_co2(s.dose.co2);
    out->set_fed_heat(s.dose.heat);
    out->set_fed(s.dose.fed());
  }
  return r;
}

v1::SweepReply ToSweepReply(const core::SweepAnswer& answer) {
  v1::SweepReply r;
  for (const core::Departure& d : answer.departures) {
    v1::Departure* out = r.add_departures();
    out->set_start_s(d.start_s);
    if (d.t_fed_0_3_s) out->set_t_fed_0_3_s(*d.t_fed_0_3_s);
    if (d.t_fed_1_s) out->set_t_fed_1_s(*d.t_fed_1_s);
    if (d.earliest_t_fed_0_3_s) out->set_earliest_t_fed_0_3_s(*d.earliest_t_fed_0_3_s);
    if (d.earliest_t_fed_1_s) out->set_earliest_t_fed_1_s(*d.earliest_t_fed_1_s);
  }
  if (answer.latest_safe_start_s) r.set_latest_safe_start_s(*answer.latest_safe_start_s);
  if (answer.latest_safe_start_high_s) r.set_latest_safe_start_high_s(*answer.latest_safe_start_high_s);
  r.set_band(answer.band);
  r.set_full_scale_time(answer.full_scale_time);
  return r;
}

v1::SensorSeriesReply ToSensorSeriesReply(const core::Sensor& sensor) {
  v1::SensorSeriesReply r;
  r.set_id(sensor.id);
  r.set_kind(std::string(core::KindName(sensor.kind)));
  r.set_quantity(std::string(core::QuantityName(sensor.quantity)));
  r.set_unit(std::string(core::UnitOf(sensor.quantity)));
  ToVec(sensor.position, r.mutable_position_m());
  r.mutable_times_s()->Add(sensor.series.times_s.begin(), sensor.series.times_s.end());
  r.mutable_values()->Add(sensor.series.values.begin(), sensor.series.values.end());
  return r;
}

namespace {

// `n` in a reply field of type T (int32 or uint32), at most its largest value.
template <typename T>
T Clamp(std::uint64_t n) {
  return static_cast<T>(std::min<std::uint64_t>(n, static_cast<std::uint64_t>(std::numeric_limits<T>::max())));
}

}  // namespace

void SetStreamFacts(const metrics::StreamFacts& facts, v1::ServerStatusReply& r) {
  r.set_scenes(Clamp<std::uint32_t>(facts.scenes));
  r.set_sessions(Clamp<std::uint32_t>(facts.sessions));
  r.set_keyframes_sent(facts.keyframes_sent);
  r.set_frames_computed(facts.frames_computed);
  r.set_frame_cache_bytes(facts.frame_cache_bytes);
  r.set_frame_cache_lookups(facts.frame_cache_lookups);
}

v1::ServerStatusReply ToServerStatusReply(const metrics::Snapshot& s) {
  v1::ServerStatusReply r;
  r.set_server_version(s.version);
  r.set_uptime_s(s.uptime_s);
  r.set_experiments(Clamp<std::int32_t>(s.experiments));
  if (s.connections) r.set_connections(Clamp<std::int32_t>(*s.connections));
  r.set_requests_served(s.requests_served);
  SetStreamFacts(s.stream, r);
  r.set_resident_bytes(s.resident_bytes);
  r.set_live_experiments(Clamp<std::uint32_t>(s.live_experiments));
  for (const metrics::RequestCount& c : s.requests) {
    v1::RequestCount* out = r.add_requests();
    out->set_kind(c.kind);
    out->set_outcome(c.outcome);
    out->set_count(c.count);
    out->set_total_ms(c.total_ms);
  }
  return r;
}

}  // namespace ts::service
