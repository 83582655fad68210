#include "ts/service/convert_queries.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

#include "ts/service/metadata.h"
#include "ts/service/query_limits.h"

namespace ts::service {
namespace {

// Waypoints and probe points may sit on the tunnel's faces up to rounding (the CLI's tolerance).
constexpr double kInsideToleranceM = 1e-6;

core::Vec3 FromVec(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

void ToVec(const core::Vec3& p, v1::Vec3* out) {
  out->set_x(p.x);
  out->set_y(p.y);
  out->set_z(p.z);
}

bool Finite(const core::Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string Show(const core::Vec3& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", p.x, p.y, p.z);
  return buf;
}

RequestError Invalid(std::string message, std::string field) {
  return {Status::InvalidArgument(std::move(message)), std::move(field)};
}

RequestError TooMany(std::size_t n, std::size_t limit, const std::string& what, std::string field) {
  return {Status::ResourceExhausted(std::to_string(n) + " " + what + " exceed the limit of " + std::to_string(limit)),
          std::move(field)};
}

std::optional<RequestError> CheckTime(double t, const std::string& field) {
  if (!std::isfinite(t)) return Invalid(field + " must be a finite number of seconds", field);
  return std::nullopt;
}

// A point the tunnel must contain: `what` names it in the message ("point 2", "from_m").
std::optional<RequestError> CheckInside(const core::Vec3& p, const core::Tunnel& tunnel, double tolerance,
                                        const std::string& what, const std::string& field) {
  if (!Finite(p)) return Invalid(what + " is not a finite position", field);
  if (!tunnel.Contains(p, tolerance)) return Invalid(what + " " + Show(p) + " is outside the tunnel", field);
  return std::nullopt;
}

// One of `names` (the first is the default, also meant by ""); `field` names the request field.
template <typename E, std::size_t N>
Checked<E> Choose(const std::string& text, const std::array<std::pair<std::string_view, E>, N>& names,
                  const std::string& field) {
  if (text.empty()) return names[0].second;
  std::string known;
  for (const auto& [name, value] : names) {
    if (name == text) return value;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  return Invalid("unknown " + field + " '" + text + "' (known: " + known + ")", field);
}

// The validated walk shared by dose and sweep.
Checked<DoseSpec> ToWalk(const google::protobuf::RepeatedPtrField<v1::RouteWaypoint>& waypoints,
                         std::optional<double> speed_m_s, const std::string& mode, const std::string& activity,
                         const std::string& rule, const std::string& method, const core::Experiment& experiment) {
  static constexpr std::array<std::pair<std::string_view, core::DoseMode>, 2> kModes{
      {{"seed", core::DoseMode::kSeed}, {"fds", core::DoseMode::kFds}}};
  static constexpr std::array<std::pair<std::string_view, core::Activity>, 3> kActivities{
      {{"light", core::Activity::kLight}, {"rest", core::Activity::kRest}, {"heavy", core::Activity::kHeavy}}};
  static constexpr std::array<std::pair<std::string_view, core::DoseRule>, 2> kRules{
      {{"trapezoid", core::DoseRule::kTrapezoid}, {"seed-samples", core::DoseRule::kSeedSamples}}};

  DoseSpec spec;
  core::DoseQuery& q = spec.query;
  const auto n = static_cast<std::size_t>(waypoints.size());
  if (n == 0) return Invalid("the route has no waypoints", "waypoints");
  if (n > kMaxRouteWaypoints) return TooMany(n, kMaxRouteWaypoints, "waypoints", "waypoints");
  if (speed_m_s && !(*speed_m_s > 0 && std::isfinite(*speed_m_s)))
    return Invalid("speed_m_s must be a positive number of m/s", "speed_m_s");
  q.speed_m_s = speed_m_s;
  q.route.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const v1::RouteWaypoint& w = waypoints[static_cast<int>(i)];
    const std::string what = "waypoint " + std::to_string(i + 1);
    const core::Vec3 p = FromVec(w.position_m());
    if (auto e = CheckInside(p, experiment.info.tunnel, kInsideToleranceM, what, "waypoints")) return *e;
    if (w.has_time_s() && !std::isfinite(w.time_s()))
      return Invalid(what + " has a time that is not finite", "waypoints");
    if (!speed_m_s && !w.has_time_s())
      return Invalid(what + " has no time_s and the request no speed_m_s", "waypoints");
    q.route.push_back({p, w.has_time_s() ? std::optional<double>(w.time_s()) : std::nullopt});
  }
  auto m = Choose(mode, kModes, "mode");
  if (auto* e = std::get_if<RequestError>(&m)) return std::move(*e);
  q.dose.mode = std::get<core::DoseMode>(m);
  auto a = Choose(activity, kActivities, "activity");
  if (auto* e = std::get_if<RequestError>(&a)) return std::move(*e);
  q.dose.activity = std::get<core::Activity>(a);
  auto r = Choose(rule, kRules, "rule");
  if (auto* e = std::get_if<RequestError>(&r)) return std::move(*e);
  q.rule = std::get<core::DoseRule>(r);
  auto interpolation = ToMethod(method);
  if (auto* e = std::get_if<RequestError>(&interpolation)) return std::move(*e);
  spec.method = std::get<core::InterpolationMethod>(interpolation);
  q.max_steps = kMaxRouteSteps;
  q.start_time_s = core::RecordSpan(experiment).min;
  return spec;
}

}  // namespace

Checked<core::InterpolationMethod> ToMethod(const std::string& name) {
  if (name.empty()) return core::kDefaultInterpolationMethod;
  auto method = core::ParseInterpolationMethod(name);
  if (!method.ok()) return RequestError{method.status(), "method"};
  return *method;
}

Checked<ProbeSpec> ToProbeSpec(const v1::ProbeRequest& request, const core::Experiment& experiment) {
  ProbeSpec spec;
  if (auto e = CheckTime(request.time_s(), "time_s")) return *e;
  spec.time_s = request.time_s();
  if (request.fields().empty()) return Invalid("no field requested", "fields");
  for (const std::string& name : request.fields()) {
    auto field = core::ParseField(name);
    if (!field.ok()) return RequestError{field.status(), "fields"};
    spec.fields.push_back(*field);
  }
  const auto n = static_cast<std::size_t>(request.points_size());
  if (n == 0) return Invalid("no point given", "points");
  if (n > kMaxProbePoints) return TooMany(n, kMaxProbePoints, "points", "points");
  spec.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3 p = FromVec(request.points(static_cast<int>(i)));
    if (auto e = CheckInside(p, experiment.info.tunnel, kInsideToleranceM, "point " + std::to_string(i + 1), "points"))
      return *e;
    spec.points.push_back(p);
  }
  auto method = ToMethod(request.method());
  if (auto* e = std::get_if<RequestError>(&method)) return std::move(*e);
  spec.method = std::get<core::InterpolationMethod>(method);
  return spec;
}

Checked<VisibilitySpec> ToVisibilitySpec(const v1::VisibilityRequest& request, const core::Experiment& experiment) {
  VisibilitySpec spec;
  if (auto e = CheckTime(request.time_s(), "time_s")) return *e;
  spec.time_s = request.time_s();
  spec.from = FromVec(request.from_m());
  // The core's own tolerance for the eye (core/queries.h), so that every point it accepts passes.
  if (auto e = CheckInside(spec.from, experiment.info.tunnel, 1e-9, "from point", "from_m")) return *e;
  spec.direction = FromVec(request.direction());
  if (!Finite(spec.direction) || (spec.direction.x == 0 && spec.direction.y == 0 && spec.direction.z == 0))
    return Invalid("direction must be a finite, non-zero vector", "direction");
  if (!std::isfinite(request.fixed_step_m()) || request.fixed_step_m() < 0)
    return Invalid("fixed_step_m must be 0 (exact) or a positive number of metres", "fixed_step_m");
  spec.options.fixed_step_m = request.fixed_step_m();
  auto method = ToMethod(request.method());
  if (auto* e = std::get_if<RequestError>(&method)) return std::move(*e);
  spec.method = std::get<core::InterpolationMethod>(method);
  return spec;
}

namespace {

// The band a dose or sweep request asks for (none when band_sigmas is absent).
std::optional<RequestError> SetBand(bool has, double sigmas, core::DoseQuery& q) {
  if (!has) return std::nullopt;
  if (!(sigmas >= 0) || !std::isfinite(sigmas))
    return Invalid("band_sigmas must be a finite number >= 0", "band_sigmas");
  q.band = true;
  q.band_sigmas = sigmas;
  return std::nullopt;
}

}  // namespace

Checked<DoseSpec> ToDoseSpec(const v1::DoseRequest& request, const core::Experiment& experiment) {
  auto spec =
      ToWalk(request.waypoints(), request.has_speed_m_s() ? std::optional<double>(request.speed_m_s()) : std::nullopt,
             request.mode(), request.activity(), request.rule(), request.method(), experiment);
  if (auto* e = std::get_if<RequestError>(&spec)) return std::move(*e);
  if (auto e = SetBand(request.has_band_sigmas(), request.band_sigmas(), std::get<DoseSpec>(spec).query)) return *e;
  if (request.has_start_time_s()) {
    if (auto e = CheckTime(request.start_time_s(), "start_time_s")) return *e;
    std::get<DoseSpec>(spec).query.start_time_s = request.start_time_s();
  }
  return spec;
}

Checked<SweepSpec> ToSweepSpec(const v1::SweepRequest& request, const core::Experiment& experiment,
                               std::size_t max_total_steps) {
  if (!(request.speed_m_s() > 0) || !std::isfinite(request.speed_m_s()))
    return Invalid("speed_m_s must be a positive number of m/s (a sweep walks at a speed)", "speed_m_s");
  auto walk = ToWalk(request.waypoints(), request.speed_m_s(), request.mode(), request.activity(), request.rule(),
                     request.method(), experiment);
  if (auto* e = std::get_if<RequestError>(&walk)) return std::move(*e);
  SweepSpec spec{std::get<DoseSpec>(std::move(walk)), request.from_s(), request.to_s(), request.every_s(),
                 max_total_steps};
  if (auto e = SetBand(request.has_band_sigmas(), request.band_sigmas(), spec.walk.query)) return *e;
  if (auto e = CheckTime(spec.from_s, "from_s")) return *e;
  if (auto e = CheckTime(spec.to_s, "to_s")) return *e;
  if (spec.to_s < spec.from_s) return Invalid("to_s must not be before from_s", "to_s");
  if (!(spec.every_s > 0) || !std::isfinite(spec.every_s))
    return Invalid("every_s must be a positive number of seconds", "every_s");
  if (core::SweepDepartures(spec.from_s, spec.to_s, spec.every_s) > static_cast<double>(kMaxSweepDepartures)) {
    return RequestError{
        Status::ResourceExhausted("sweep: more than " + std::to_string(kMaxSweepDepartures) + " departures"),
        "every_s"};
  }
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

v1::ServerStatusReply ToServerStatusReply(const ServerStatusFacts& facts) {
  v1::ServerStatusReply r;
  r.set_server_version(facts.server_version);
  r.set_uptime_s(facts.uptime_s);
  r.set_experiments(facts.experiments);
  if (facts.connections) r.set_connections(*facts.connections);
  r.set_requests_served(facts.requests_served);
  return r;
}

}  // namespace ts::service
