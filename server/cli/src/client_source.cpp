#include "client_source.h"

#include <algorithm>
#include <array>

#include "questions.h"
#include "ts/core/query_names.h"
#include "ts/proto/envelope.h"
#include "ts/service/service.h"
#include "tunnelsight.pb.h"

namespace ts::cli {
namespace {

core::Vec3 ToVec3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> FromVec3(const core::Vec3& v) { return {v.x, v.y, v.z}; }

Status BadReply(const std::string& what) { return Status::Internal("the server's " + what + " reply is malformed"); }

std::vector<client::RouteWaypoint> Waypoints(const std::vector<core::Waypoint>& route) {
  std::vector<client::RouteWaypoint> out;
  out.reserve(route.size());
  for (const auto& w : route) out.push_back({FromVec3(w.position), w.time_s});
  return out;
}

// A reply's data extent, when the experiment was live.
std::optional<LiveExtent> LiveOf(const std::optional<client::DataExtent>& data) {
  if (!data || !data->live) return std::nullopt;
  return LiveExtent{data->until_s, data->rows, data->reaches_s};
}

Result<core::RayEnd> ParseRayEnd(const std::string& name) {
  for (core::RayEnd end : {core::RayEnd::kThreshold, core::RayEnd::kWall, core::RayEnd::kCeiling, core::RayEnd::kRoad,
                           core::RayEnd::kPortal, core::RayEnd::kCap}) {
    if (core::RayEndName(end) == name) return end;
  }
  return BadReply("visibility");
}

core::DoseTotals ToTotals(const client::DoseTotals& t) { return {t.gas, t.co2, t.heat}; }

std::optional<core::DoseCrossing> ToCrossing(const std::optional<client::DoseCrossing>& c) {
  if (!c) return std::nullopt;
  return core::DoseCrossing{c->time_s, ToVec3(c->position_m)};
}

core::CorrelationFit ToFit(const client::CorrelationFit& f) {
  core::CorrelationFit out;
  out.correlation = {f.intercept, f.slope, f.along_x, f.x_ref_m};
  out.slope_fitted = f.slope_fitted;
  out.along_x_fitted = f.along_x_fitted;
  out.slope_clamped = f.slope_clamped;
  out.samples = f.samples > 0 ? static_cast<std::size_t>(f.samples) : 0;
  out.rms_residual = f.rms_residual;
  out.value_spread = f.value_spread;
  return out;
}

Result<core::QuantityCalibration> ToCalibration(const client::QuantityCalibration& c) {
  core::QuantityCalibration out;
  const auto q = std::find_if(core::kAllMeasuredQuantities.begin(), core::kAllMeasuredQuantities.end(),
                              [&](core::MeasuredQuantity m) { return core::MeasuredQuantityName(m) == c.quantity; });
  if (q == core::kAllMeasuredQuantities.end()) return BadReply("metadata");
  out.quantity = *q;
  out.has_sensors = c.has_sensors;
  out.default_correlation = ToFit(c.default_fit).correlation;
  out.whole = ToFit(c.whole);
  for (const auto& w : c.windows) out.windows.push_back({w.t_begin_s, w.t_end_s, ToFit(w)});
  out.residual_radius_m = c.residual_radius_m;
  out.residual_loo_rms = c.residual_loo_rms;
  out.residual_loo_samples = c.residual_loo_samples > 0 ? static_cast<std::size_t>(c.residual_loo_samples) : 0;
  return out;
}

core::RouteDose ToRouteDose(const client::DoseResult& r) {
  core::RouteDose d;
  d.total = ToTotals(r.totals);
  d.fed_0_3 = ToCrossing(r.fed_0_3);
  d.fed_1 = ToCrossing(r.fed_1);
  d.steps.reserve(r.steps.size());
  for (const auto& s : r.steps) {
    d.steps.push_back({{s.time_s, ToVec3(s.position_m)},
                       {s.temperature_c, s.o2_pct, s.co_ppm, s.co2_pct, s.optical_density_per_m, s.visibility_m},
                       {s.fed_gas, s.fed_co2, s.fed_heat}});
  }
  return d;
}

}  // namespace

std::unique_ptr<ClientSource> ClientSource::Remote(ServerAddress server, std::string token, client::TlsOptions tls) {
  std::unique_ptr<ClientSource> source(new ClientSource());
  source->where_ = "on " + server.text;
  source->server_ = std::move(server);
  source->token_ = std::move(token);
  source->tls_ = std::move(tls);
  return source;
}

std::unique_ptr<ClientSource> ClientSource::Local(store::ExperimentStore& store, std::string db) {
  std::unique_ptr<ClientSource> source(new ClientSource());
  source->where_ = "in " + db;
  source->service_ = std::make_unique<service::Service>(store);
  service::Service* service = source->service_.get();
  // The user holds the file: read access, as a server without tokens gives everyone.
  source->client_ = client::Client::InProcess(
      [service](const std::string& bytes) {
        ::tunnelsight::v1::Envelope request;
        if (!request.ParseFromString(bytes))
          return proto::MakeErrorReply(0, Status::Internal("the request is not an Envelope")).SerializeAsString();
        return service->Handle(request).SerializeAsString();
      },
      service::ServiceOptions::kDefaultServerVersion, "read");
  return source;
}

ClientSource::~ClientSource() = default;

Result<client::Client*> ClientSource::Connection() {
  if (!client_) {
    client::ConnectOptions options;
    options.token = token_;
    options.client_name = "tunnelsight-cli";
    options.tls = tls_;
    auto connected = client::Client::Connect(server_->host, server_->port, options);
    if (!connected.ok()) return Failure(connected.status());
    client_ = std::move(connected).value();
  }
  return client_.get();
}

void ClientSource::Disconnect() {
  if (server_) client_.reset();
}

Status ClientSource::Failure(const Status& status) const {
  if (status.code() != StatusCode::kUnavailable || !server_) return status;
  return Status::Unavailable("cannot reach the server at " + server_->text + ": " + status.message());
}

Result<std::vector<ListedExperiment>> ClientSource::List() {
  auto c = Connection();
  if (!c.ok()) return c.status();
  auto list = (*c)->ListExperiments();
  if (!list.ok()) return Failure(list.status());
  std::vector<ListedExperiment> out;
  for (const auto& e : *list) {
    out.push_back(
        {{e.name, e.title, e.scale, e.sensor_count, e.start_time_s, e.end_time_s, e.imported_at_unix_s, e.ignition_s},
         e.live});
  }
  return out;
}

Result<ExperimentDescription> ClientSource::Describe(const std::string& experiment) {
  auto c = Connection();
  if (!c.ok()) return c.status();
  auto m = (*c)->GetMetadata(experiment);
  if (!m.ok()) return Failure(m.status());
  ExperimentDescription d;
  core::ExperimentInfo& i = d.info;
  i.name = m->name;
  i.title = m->title;
  i.description = m->description;
  i.source = m->source;
  i.scale = m->scale;
  i.scale_factor = m->scale_factor;
  i.tunnel = {m->tunnel_size_m[0], m->tunnel_size_m[1], m->tunnel_size_m[2], m->tunnel_cross_section};
  i.fire = {ToVec3(m->fire_base_centre_m), ToVec3(m->fire_size_m), m->peak_hrr_kw, m->ignition_s};
  i.ventilation = {m->ventilation_kind, m->ventilation_velocity_m_s, m->ventilation_direction};
  i.thresholds = {m->fire_temperature_c, m->visibility_factor, m->max_visibility_m};
  for (const auto& [name, range] : m->ranges) i.ranges[name] = {range.first, range.second};
  i.derivation = m->derivation;
  for (const auto& s : m->sensors) {
    if (s.sample_count < 0 || s.missing_count < 0) return BadReply("metadata");
    d.sensors.push_back({s.id, s.kind, s.quantity, s.unit, ToVec3(s.position_m),
                         static_cast<std::size_t>(s.sample_count), static_cast<std::size_t>(s.missing_count)});
  }
  d.signals = m->signals;
  if (m->live) {
    d.live = LiveRecording{m->live->late_window_s,
                           {m->live->readings_until_s, m->live->readings_rows},
                           {m->live->signals_until_s, m->live->signals_rows}};
  }
  for (const auto& quantity : m->calibration) {
    auto q = ToCalibration(quantity);
    if (!q.ok()) return q.status();
    d.calibration.push_back(std::move(q).value());
  }
  return d;
}

Result<ProbeAnswer> ClientSource::Probe(const ProbeQuestion& q) {
  auto c = Connection();
  if (!c.ok()) return c.status();
  client::ProbeRequest request;
  request.experiment = q.experiment;
  request.time_s = q.t_s;
  request.fields.clear();
  for (core::Field f : q.fields) request.fields.emplace_back(core::FieldName(f));
  for (const auto& p : q.points) request.points.push_back(FromVec3(p));
  request.method = core::InterpolationMethodName(q.method);
  auto r = (*c)->Probe(request);
  if (!r.ok()) return Failure(r.status());
  if (r->fields.size() != q.fields.size()) return BadReply("probe");
  ProbeAnswer answer;
  for (auto& f : r->fields) {
    if (f.values.size() != q.points.size()) return BadReply("probe");
    answer.values.push_back(std::move(f.values));
    answer.sources.push_back(f.source);
  }
  answer.live = LiveOf(r->data);
  return answer;
}

Result<OnData<core::VisibilityAnswer>> ClientSource::Visibility(const VisibilityQuestion& q) {
  auto c = Connection();
  if (!c.ok()) return c.status();
  client::VisibilityRequest request;
  request.experiment = q.experiment;
  request.time_s = q.t_s;
  request.from_m = FromVec3(q.from);
  request.direction = FromVec3(q.direction);
  request.method = core::InterpolationMethodName(q.method);
  request.fixed_step_m = q.options.fixed_step_m;
  auto r = (*c)->Visibility(request);
  if (!r.ok()) return Failure(r.status());
  auto reason = ParseRayEnd(r->reason);
  if (!reason.ok()) return reason.status();
  return OnData<core::VisibilityAnswer>{{{r->distance_m, *reason, ToVec3(r->end_m), r->optical_depth}, r->full_scale},
                                        LiveOf(r->data)};
}

Result<OnData<core::DoseAnswer>> ClientSource::Dose(const DoseQuestion& q) {
  auto c = Connection();
  if (!c.ok()) return c.status();
  client::DoseRequest request;
  request.experiment = q.experiment;
  request.waypoints = Waypoints(q.route);
  request.speed_m_s = q.speed_m_s;
  request.start_time_s = q.start_time_s;
  request.mode = core::ChoiceName(core::kDoseModeNames, q.dose.mode);
  request.activity = core::ChoiceName(core::kActivityNames, q.dose.activity);
  request.rule = core::ChoiceName(core::kDoseRuleNames, q.rule);
  request.method = core::InterpolationMethodName(q.method);
  request.band_sigmas = q.band_sigmas;
  auto r = (*c)->Dose(request);
  if (!r.ok()) return Failure(r.status());
  core::DoseAnswer answer{ToRouteDose(*r), r->full_scale_time, std::nullopt};
  if (r->band) {
    const client::DoseBand& b = *r->band;
    answer.band = core::DoseBand{b.sigmas,
                                 ToTotals(b.low),
                                 ToTotals(b.high),
                                 ToCrossing(b.earliest_fed_0_3),
                                 ToCrossing(b.earliest_fed_1),
                                 ToCrossing(b.latest_fed_0_3),
                                 ToCrossing(b.latest_fed_1)};
  }
  return OnData<core::DoseAnswer>{std::move(answer), LiveOf(r->data)};
}

Result<OnData<core::SweepAnswer>> ClientSource::Sweep(const SweepQuestion& q) {
  auto c = Connection();
  if (!c.ok()) return c.status();
  client::SweepRequest request;
  request.experiment = q.walk.experiment;
  request.waypoints = Waypoints(q.walk.route);
  request.speed_m_s = q.walk.speed_m_s.value_or(0);
  request.mode = core::ChoiceName(core::kDoseModeNames, q.walk.dose.mode);
  request.activity = core::ChoiceName(core::kActivityNames, q.walk.dose.activity);
  request.rule = core::ChoiceName(core::kDoseRuleNames, q.walk.rule);
  request.method = core::InterpolationMethodName(q.walk.method);
  request.from_s = q.from_s;
  request.to_s = q.to_s;
  request.every_s = q.every_s;
  request.band_sigmas = q.walk.band_sigmas;
  auto r = (*c)->Sweep(request);
  if (!r.ok()) return Failure(r.status());
  core::SweepAnswer answer;
  for (const auto& d : r->departures)
    answer.departures.push_back({d.start_s, d.t_fed_0_3_s, d.t_fed_1_s, d.earliest_t_fed_0_3_s, d.earliest_t_fed_1_s});
  answer.latest_safe_start_s = r->latest_safe_start_s;
  answer.latest_safe_start_high_s = r->latest_safe_start_high_s;
  answer.band = r->band;
  answer.full_scale_time = r->full_scale_time;
  return OnData<core::SweepAnswer>{std::move(answer), LiveOf(r->data)};
}

Result<core::Sensor> ClientSource::Series(const SeriesQuestion& q) {
  auto c = Connection();
  if (!c.ok()) return c.status();
  auto r = (*c)->GetSensorSeries(q.experiment, q.sensor_id);
  if (!r.ok()) return Failure(r.status());
  const auto kind = core::ParseKind(r->kind);
  const auto quantity = core::ParseQuantity(r->quantity);
  if (!kind || !quantity || r->times_s.size() != r->values.size()) return BadReply("sensor series");
  core::Sensor s;
  s.id = r->id;
  s.kind = *kind;
  s.quantity = *quantity;
  s.position = ToVec3(r->position_m);
  s.series.times_s = std::move(r->times_s);
  s.series.values = std::move(r->values);
  return s;
}

}  // namespace ts::cli
