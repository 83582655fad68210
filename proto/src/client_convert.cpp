#include "client_convert.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace ts::client {
namespace {

// Little-endian float32 bytes to floats.
std::vector<float> DecodeFloats(const std::string& bytes) {
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  if constexpr (std::endian::native == std::endian::big) {
    for (float& f : out) {
      std::uint32_t u = std::bit_cast<std::uint32_t>(f);
      u = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
      f = std::bit_cast<float>(u);
    }
  }
  return out;
}

void ToWaypoints(const std::vector<RouteWaypoint>& waypoints,
                 google::protobuf::RepeatedPtrField<v1::RouteWaypoint>* out) {
  out->Reserve(static_cast<int>(waypoints.size()));
  for (const RouteWaypoint& w : waypoints) {
    v1::RouteWaypoint* p = out->Add();
    *p->mutable_position_m() = ToProto(w.position_m);
    if (w.time_s) p->set_time_s(*w.time_s);
  }
}

ExperimentEntry FromEntry(const v1::ExperimentEntry& e) {
  return {
      e.name(),       e.title(), e.scale(), e.sensor_count(), e.start_time_s(), e.end_time_s(), e.imported_at_unix_s(),
      e.ignition_s(), e.live()};
}

DoseCrossing FromCrossing(const v1::DoseCrossing& c) { return {c.time_s(), FromProto(c.position_m())}; }

// A proto3 optional scalar as a std::optional.
std::optional<double> IfPresent(bool present, double value) {
  return present ? std::optional<double>(value) : std::nullopt;
}

// A reply's DataExtent, when it carries one.
std::optional<DataExtent> FromExtent(bool present, const v1::DataExtent& d) {
  if (!present) return std::nullopt;
  return DataExtent{d.live(), d.until_s(), d.rows(), d.reaches_s()};
}

DoseTotals FromTotals(const v1::DoseTotals& t) { return {t.fed(), t.gas(), t.co2(), t.heat(), t.governing()}; }

CorrelationFit FromFit(const v1::CorrelationFit& f) {
  return {f.intercept(),    f.slope(),   f.along_x(),      f.x_ref_m(),      f.slope_fitted(), f.along_x_fitted(),
          f.slope_clamped(), f.samples(), f.rms_residual(), f.value_spread(), f.t_begin_s(),    f.t_end_s()};
}

// Scenes and sessions (scene_client.cpp).

// One field's values, decoded; kInternal when the bytes do not match the grid (a server bug).
Result<KeyframeField> Decode(const v1::EncodedField& f, std::size_t points) {
  KeyframeField out;
  out.name = f.name();
  out.unit = f.unit();
  out.max_abs_error = f.max_abs_error();
  out.values.resize(points);
  const std::string& bytes = f.values();
  auto size_error = [&](std::size_t per) {
    return Status::Internal("field '" + f.name() + "' has " + std::to_string(bytes.size()) + " bytes, not " +
                            std::to_string(points * per));
  };
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  switch (f.encoding()) {
    case v1::ENCODING_FLOAT32: {
      out.encoding = Encoding::kFloat32;
      if (bytes.size() != points * 4) return size_error(4);
      for (std::size_t i = 0; i < points; ++i) {
        const std::uint32_t bits = std::uint32_t{data[4 * i]} | (std::uint32_t{data[4 * i + 1]} << 8) |
                                   (std::uint32_t{data[4 * i + 2]} << 16) | (std::uint32_t{data[4 * i + 3]} << 24);
        out.values[i] = std::bit_cast<float>(bits);
      }
      return out;
    }
    case v1::ENCODING_QUANT16:
    case v1::ENCODING_QUANT8: {
      const bool wide = f.encoding() == v1::ENCODING_QUANT16;
      out.encoding = wide ? Encoding::kQuant16 : Encoding::kQuant8;
      const std::size_t per = wide ? 2 : 1;
      if (bytes.size() != points * per) return size_error(per);
      const std::uint32_t nan_code = wide ? 0xFFFFu : 0xFFu;
      const double offset = f.offset();
      const double scale = f.scale();
      for (std::size_t i = 0; i < points; ++i) {
        const std::uint32_t code =
            wide ? (std::uint32_t{data[2 * i]} | (std::uint32_t{data[2 * i + 1]} << 8)) : std::uint32_t{data[i]};
        out.values[i] = code == nan_code ? std::numeric_limits<float>::quiet_NaN()
                                         : static_cast<float>(offset + static_cast<double>(code) * scale);
      }
      return out;
    }
    default:
      return Status::Internal("field '" + f.name() + "' has an unknown encoding");
  }
}

}  // namespace

Result<v1::GetFrameRequest> ToProto(const FrameRequest& request) {
  if (request.region_lo_m.has_value() != request.region_hi_m.has_value()) {
    return Status::InvalidArgument("a region needs both region_lo_m and region_hi_m");
  }
  v1::GetFrameRequest out;
  out.set_experiment(request.experiment);
  out.set_time_s(request.time_s);
  for (const auto& f : request.fields) out.add_fields(f);
  if (request.region_lo_m) {
    *out.mutable_region()->mutable_lo_m() = ToProto(*request.region_lo_m);
    *out.mutable_region()->mutable_hi_m() = ToProto(*request.region_hi_m);
  }
  out.set_nx(request.nx);
  out.set_ny(request.ny);
  out.set_nz(request.nz);
  return out;
}

std::vector<ExperimentEntry> FromProto(const v1::ListExperimentsReply& reply) {
  std::vector<ExperimentEntry> out;
  out.reserve(static_cast<std::size_t>(reply.experiments_size()));
  for (const auto& e : reply.experiments()) out.push_back(FromEntry(e));
  return out;
}

ExperimentMetadata FromProto(const v1::GetMetadataReply& r) {
  ExperimentMetadata m;
  m.name = r.name();
  m.title = r.title();
  m.description = r.description();
  m.source = r.source();
  m.scale = r.scale();
  m.scale_factor = r.scale_factor();
  m.ambient_temperature_c = r.ambient_temperature_c();
  m.tunnel_size_m = {r.tunnel().length_m(), r.tunnel().width_m(), r.tunnel().height_m()};
  m.tunnel_cross_section = r.tunnel().cross_section();
  m.fire_base_centre_m = FromProto(r.fire().base_centre_m());
  m.fire_size_m = FromProto(r.fire().size_m());
  if (r.fire().has_peak_hrr_kw()) m.peak_hrr_kw = r.fire().peak_hrr_kw();
  if (r.fire().hrr_times_s_size() == r.fire().hrr_kw_size()) {
    m.hrr_times_s.assign(r.fire().hrr_times_s().begin(), r.fire().hrr_times_s().end());
    m.hrr_kw.assign(r.fire().hrr_kw().begin(), r.fire().hrr_kw().end());
  }
  m.ventilation_kind = r.ventilation().kind();
  m.ventilation_direction = r.ventilation().direction();
  if (r.ventilation().has_velocity_m_s()) m.ventilation_velocity_m_s = r.ventilation().velocity_m_s();
  m.fire_temperature_c = r.thresholds().fire_temperature_c();
  m.visibility_factor = r.thresholds().visibility_factor();
  m.max_visibility_m = r.thresholds().max_visibility_m();
  for (const auto& [name, range] : r.ranges()) m.ranges[name] = {range.min(), range.max()};
  m.start_time_s = r.start_time_s();
  m.ignition_s = r.ignition_s();
  m.end_time_s = r.end_time_s();
  m.keyframe_times_s.assign(r.keyframe_times_s().begin(), r.keyframe_times_s().end());
  m.sensors.reserve(static_cast<std::size_t>(r.sensors_size()));
  for (const auto& s : r.sensors()) {
    m.sensors.push_back(
        {s.id(), s.kind(), s.quantity(), s.unit(), FromProto(s.position_m()), s.sample_count(), s.missing_count()});
  }
  m.derivation.insert(r.derivation().begin(), r.derivation().end());
  m.signals.assign(r.signals().begin(), r.signals().end());
  for (const auto& c : r.calibration()) {
    QuantityCalibration q{c.quantity(),          c.unit(),
                          c.slope_unit(),        c.has_sensors(),
                          FromFit(c.default_fit()), FromFit(c.whole()),
                          {},                    c.residual_radius_m(),
                          c.residual_loo_rms(),  c.residual_loo_samples()};
    for (const auto& w : c.windows()) q.windows.push_back(FromFit(w));
    m.calibration.push_back(std::move(q));
  }
  if (r.has_live() && r.live().live()) {
    const auto& l = r.live();
    m.live = LiveState{l.late_window_s(),   l.readings_until_s(), l.readings_rows(),
                       l.signals_until_s(), l.signals_rows(),     {l.signals().begin(), l.signals().end()}};
  }
  return m;
}

Result<Frame> FromProto(const v1::GetFrameReply& r) {
  if (r.nx() < 1 || r.ny() < 1 || r.nz() < 1) {
    return Status::Internal("the server sent a frame with an empty grid");
  }
  Frame f;
  f.time_s = r.time_s();
  f.origin_m = FromProto(r.origin_m());
  f.spacing_m = FromProto(r.spacing_m());
  f.nx = r.nx();
  f.ny = r.ny();
  f.nz = r.nz();
  const std::size_t cells =
      static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny) * static_cast<std::size_t>(f.nz);
  for (const auto& field : r.fields()) {
    if (field.values().size() != cells * sizeof(float)) {
      return Status::Internal("the server sent field '" + field.name() + "' with " +
                              std::to_string(field.values().size()) + " bytes for " + std::to_string(cells) + " cells");
    }
    f.fields[field.name()] = DecodeFloats(field.values());
  }
  return f;
}

v1::ProbeRequest ToProto(const ProbeRequest& request) {
  v1::ProbeRequest out;
  out.set_experiment(request.experiment);
  out.set_time_s(request.time_s);
  for (const auto& f : request.fields) out.add_fields(f);
  out.mutable_points()->Reserve(static_cast<int>(request.points.size()));
  for (const auto& p : request.points) *out.add_points() = ToProto(p);
  out.set_method(request.method);
  return out;
}

v1::VisibilityRequest ToProto(const VisibilityRequest& request) {
  v1::VisibilityRequest out;
  out.set_experiment(request.experiment);
  out.set_time_s(request.time_s);
  *out.mutable_from_m() = ToProto(request.from_m);
  *out.mutable_direction() = ToProto(request.direction);
  out.set_method(request.method);
  out.set_fixed_step_m(request.fixed_step_m);
  return out;
}

v1::DoseRequest ToProto(const DoseRequest& request) {
  v1::DoseRequest out;
  out.set_experiment(request.experiment);
  ToWaypoints(request.waypoints, out.mutable_waypoints());
  if (request.speed_m_s) out.set_speed_m_s(*request.speed_m_s);
  if (request.start_time_s) out.set_start_time_s(*request.start_time_s);
  out.set_mode(request.mode);
  out.set_activity(request.activity);
  out.set_rule(request.rule);
  out.set_method(request.method);
  if (request.band_sigmas) out.set_band_sigmas(*request.band_sigmas);
  return out;
}

v1::SweepRequest ToProto(const SweepRequest& request) {
  v1::SweepRequest out;
  out.set_experiment(request.experiment);
  ToWaypoints(request.waypoints, out.mutable_waypoints());
  out.set_speed_m_s(request.speed_m_s);
  out.set_mode(request.mode);
  out.set_activity(request.activity);
  out.set_rule(request.rule);
  out.set_method(request.method);
  out.set_from_s(request.from_s);
  out.set_to_s(request.to_s);
  out.set_every_s(request.every_s);
  if (request.band_sigmas) out.set_band_sigmas(*request.band_sigmas);
  return out;
}

ProbeResult FromProto(const v1::ProbeReply& reply) {
  ProbeResult out;
  out.time_s = reply.time_s();
  for (const auto& f : reply.fields())
    out.fields.push_back({f.name(), f.unit(), {f.values().begin(), f.values().end()}, f.source()});
  out.data = FromExtent(reply.has_data(), reply.data());
  return out;
}

VisibilityResult FromProto(const v1::VisibilityReply& r) {
  return {r.distance_m(),    r.reason(),     FromProto(r.end_m()),
          r.optical_depth(), r.full_scale(), FromExtent(r.has_data(), r.data())};
}

DoseResult FromProto(const v1::DoseReply& r) {
  DoseResult out;
  out.totals = FromTotals(r.totals());
  if (r.has_fed_0_3()) out.fed_0_3 = FromCrossing(r.fed_0_3());
  if (r.has_fed_1()) out.fed_1 = FromCrossing(r.fed_1());
  out.full_scale_time = r.full_scale_time();
  out.steps.reserve(static_cast<std::size_t>(r.steps_size()));
  for (const v1::DoseStep& s : r.steps()) {
    out.steps.push_back({s.time_s(), FromProto(s.position_m()), s.temperature_c(), s.o2_pct(), s.co_ppm(), s.co2_pct(),
                         s.optical_density_per_m(), s.visibility_m(), s.fed_gas(), s.fed_co2(), s.fed_heat(), s.fed()});
  }
  if (r.has_band()) {
    const v1::DoseBand& b = r.band();
    DoseBand band{b.sigmas(), FromTotals(b.low()), FromTotals(b.high()), {}, {}, {}, {}};
    if (b.has_earliest_fed_0_3()) band.earliest_fed_0_3 = FromCrossing(b.earliest_fed_0_3());
    if (b.has_earliest_fed_1()) band.earliest_fed_1 = FromCrossing(b.earliest_fed_1());
    if (b.has_latest_fed_0_3()) band.latest_fed_0_3 = FromCrossing(b.latest_fed_0_3());
    if (b.has_latest_fed_1()) band.latest_fed_1 = FromCrossing(b.latest_fed_1());
    out.band = band;
  }
  out.data = FromExtent(r.has_data(), r.data());
  return out;
}

SweepResult FromProto(const v1::SweepReply& r) {
  SweepResult out;
  out.departures.reserve(static_cast<std::size_t>(r.departures_size()));
  for (const v1::Departure& d : r.departures()) {
    out.departures.push_back({d.start_s(), IfPresent(d.has_t_fed_0_3_s(), d.t_fed_0_3_s()),
                              IfPresent(d.has_t_fed_1_s(), d.t_fed_1_s()),
                              IfPresent(d.has_earliest_t_fed_0_3_s(), d.earliest_t_fed_0_3_s()),
                              IfPresent(d.has_earliest_t_fed_1_s(), d.earliest_t_fed_1_s())});
  }
  out.latest_safe_start_s = IfPresent(r.has_latest_safe_start_s(), r.latest_safe_start_s());
  out.latest_safe_start_high_s = IfPresent(r.has_latest_safe_start_high_s(), r.latest_safe_start_high_s());
  out.band = r.band();
  out.full_scale_time = r.full_scale_time();
  out.data = FromExtent(r.has_data(), r.data());
  return out;
}

SensorSeries FromProto(const v1::SensorSeriesReply& r) {
  return {r.id(),
          r.kind(),
          r.quantity(),
          r.unit(),
          FromProto(r.position_m()),
          {r.times_s().begin(), r.times_s().end()},
          {r.values().begin(), r.values().end()}};
}

ServerStatus FromProto(const v1::ServerStatusReply& r) {
  ServerStatus out;
  out.server_version = r.server_version();
  out.uptime_s = r.uptime_s();
  out.experiments = r.experiments();
  if (r.has_connections()) out.connections = r.connections();
  out.requests_served = r.requests_served();
  out.scenes = r.scenes();
  out.sessions = r.sessions();
  out.live_experiments = r.live_experiments();
  out.keyframes_sent = r.keyframes_sent();
  out.frames_computed = r.frames_computed();
  out.frame_cache_bytes = r.frame_cache_bytes();
  out.frame_cache_lookups = r.frame_cache_lookups();
  out.resident_bytes = r.resident_bytes();
  for (const auto& c : r.requests()) out.requests.push_back({c.kind(), c.outcome(), c.count(), c.total_ms()});
  return out;
}

ImportResult FromProto(const v1::ImportReply& r) {
  ImportResult out;
  out.experiment = FromEntry(r.experiment());
  out.notes.assign(r.notes().begin(), r.notes().end());
  return out;
}

v1::CreateLiveRequest ToProto(const CreateLiveRequest& request) {
  v1::CreateLiveRequest out;
  out.set_experiment_toml(request.experiment_toml);
  out.set_sensors_csv(request.sensors_csv);
  for (const auto& s : request.signals) out.add_signals(s);
  out.set_late_window_s(request.late_window_s);
  return out;
}

v1::AppendRowsRequest ToProto(const AppendRowsRequest& request) {
  v1::AppendRowsRequest out;
  out.set_experiment(request.experiment);
  out.set_table(request.table == LiveTable::kSignals ? v1::LIVE_TABLE_SIGNALS : v1::LIVE_TABLE_READINGS);
  for (const auto& c : request.columns) out.add_columns(c);
  out.mutable_times_s()->Assign(request.times_s.begin(), request.times_s.end());
  out.mutable_values()->Assign(request.values.begin(), request.values.end());
  out.set_source(request.source);
  out.set_first_line(request.first_line);
  return out;
}

CreateLiveResult FromProto(const v1::CreateLiveReply& r) {
  return {r.experiment(), r.sensor_count(), r.late_window_s()};
}

AppendRowsResult FromProto(const v1::AppendRowsReply& r) {
  return {r.appended(), r.duplicates(), r.until_s(), r.rows()};
}

CloseLiveResult FromProto(const v1::CloseLiveReply& r) {
  return {r.experiment(), r.reading_rows(), r.signal_rows(), r.start_time_s(), r.end_time_s()};
}

// Scenes and sessions (scene_client.cpp).

Result<v1::SceneSpec> ToProto(const SceneSpec& spec) {
  if (spec.box && spec.plane) return Status::InvalidArgument("a scene has a box or a plane, not both");
  v1::SceneSpec out;
  out.set_experiment(spec.experiment);
  for (const auto& f : spec.fields) out.add_fields(f);
  if (spec.box) {
    *out.mutable_box()->mutable_lo_m() = ToProto(spec.box->lo_m);
    *out.mutable_box()->mutable_hi_m() = ToProto(spec.box->hi_m);
  }
  if (spec.plane) {
    out.mutable_plane()->set_axis(spec.plane->axis == Axis::kX   ? v1::AXIS_X
                                  : spec.plane->axis == Axis::kY ? v1::AXIS_Y
                                                                 : v1::AXIS_Z);
    out.mutable_plane()->set_position_m(spec.plane->position_m);
  }
  out.set_nx(spec.nx);
  out.set_ny(spec.ny);
  out.set_nz(spec.nz);
  out.set_encoding(ToProto(spec.encoding));
  out.set_method(spec.method);
  out.set_nearest_sensor(spec.nearest_sensor);
  return out;
}

void SetPlaybackCommand(const PlaybackCommand& c, v1::PlaybackRequest& r) {
  using Kind = PlaybackCommand::Kind;
  switch (c.kind) {
    case Kind::kPlay:
      r.set_play(true);
      return;
    case Kind::kPause:
      r.set_play(false);
      return;
    case Kind::kSpeed:
      r.set_speed(c.value);
      return;
    case Kind::kSeek:
      r.set_seek_s(c.value);
      return;
    case Kind::kStep:
      r.set_step(static_cast<std::int32_t>(std::lround(c.value)));
      return;
    case Kind::kLoop:
      r.set_loop(c.value != 0);
      return;
    case Kind::kRealTime:
      r.set_real_time(true);
      return;
    case Kind::kGoLive:
      r.set_go_live(true);
      return;
  }
}

Grid FromProto(const v1::Grid& g) {
  return {FromProto(g.origin_m()), FromProto(g.spacing_m()), g.nx(), g.ny(), g.nz()};
}

SessionState FromProto(const v1::SessionState& s) {
  SessionState out;
  out.name = s.name();
  out.experiment = s.experiment();
  out.playback = FromProto(s.playback());
  if (s.has_camera()) {
    out.camera = FromProto(s.camera());
  }
  out.lead_member_id = s.lead_member_id();
  out.members = s.members();
  out.camera_version = s.camera_version();
  return out;
}

Result<Keyframe> FromProto(const v1::Keyframe& k) {
  Keyframe out;
  out.scene_id = k.scene_id();
  out.spec_version = k.spec_version();
  out.index = k.index();
  out.time_s = k.time_s();
  out.grid = FromProto(k.grid());
  out.playback = FromProto(k.playback());
  for (const auto& f : k.fields()) {
    auto field = Decode(f, out.grid.size());
    if (!field.ok()) return field.status();
    out.fields.push_back(std::move(field).value());
  }
  return out;
}

namespace {

v1::TimeSpan ToSpan(const TimeSpan& span) {
  v1::TimeSpan out;
  if (span.from_s) out.set_from_s(*span.from_s);
  if (span.to_s) out.set_to_s(*span.to_s);
  out.set_every_s(span.every_s);
  return out;
}

template <typename Repeated>
void AddPoints(const std::vector<std::array<double, 3>>& points, Repeated* out) {
  out->Reserve(static_cast<int>(points.size()));
  for (const auto& p : points) *out->Add() = ToProto(p);
}

template <typename T>
std::optional<T> Optional(bool has, T value) {
  return has ? std::optional<T>(value) : std::nullopt;
}

v1::Axis AxisOf(char axis) {
  switch (axis) {
    case 'y':
      return v1::AXIS_Y;
    case 'z':
      return v1::AXIS_Z;
    default:
      return v1::AXIS_X;
  }
}

}  // namespace

v1::HistoryRequest ToProto(const HistoryRequest& request) {
  v1::HistoryRequest out;
  out.set_experiment(request.experiment);
  for (const auto& f : request.fields) out.add_fields(f);
  AddPoints(request.points, out.mutable_points());
  *out.mutable_times() = ToSpan(request.times);
  out.set_method(request.method);
  out.set_mode(request.mode);
  out.set_activity(request.activity);
  return out;
}

v1::FrontRequest ToProto(const FrontRequest& request) {
  v1::FrontRequest out;
  out.set_experiment(request.experiment);
  out.set_field(request.field);
  out.set_level(request.level);
  if (request.y_m) out.set_y_m(*request.y_m);
  if (request.z_m) out.set_z_m(*request.z_m);
  out.set_nx(request.nx);
  *out.mutable_times() = ToSpan(request.times);
  out.set_method(request.method);
  out.set_mode(request.mode);
  out.set_activity(request.activity);
  return out;
}

v1::CompareRequest ToProto(const CompareRequest& request) {
  v1::CompareRequest out;
  out.set_experiment_a(request.experiment_a);
  out.set_experiment_b(request.experiment_b);
  for (const auto& q : request.quantities) out.add_quantities(q);
  for (const auto& id : request.sensor_ids) out.add_sensor_ids(id);
  AddPoints(request.points, out.mutable_points());
  *out.mutable_times() = ToSpan(request.times);
  out.set_time_shift_s(request.time_shift_s);
  out.set_froude(request.froude);
  out.set_method(request.method);
  out.set_include_series(request.include_series);
  return out;
}

v1::DifferenceRequest ToProto(const DifferenceRequest& request) {
  v1::DifferenceRequest out;
  out.set_experiment_a(request.experiment_a);
  out.set_experiment_b(request.experiment_b);
  out.set_field(request.field);
  out.mutable_plane()->set_axis(AxisOf(request.axis));
  out.mutable_plane()->set_position_m(request.position_m);
  out.set_nu(request.nu);
  out.set_nv(request.nv);
  out.set_since_ignition_s(request.since_ignition_s);
  out.set_time_shift_s(request.time_shift_s);
  out.set_froude(request.froude);
  out.set_method(request.method);
  return out;
}

HistoryResult FromProto(const v1::HistoryReply& reply) {
  HistoryResult out;
  out.times_s.assign(reply.times_s().begin(), reply.times_s().end());
  for (const auto& f : reply.fields())
    out.fields.push_back({f.name(), f.unit(), {f.values().begin(), f.values().end()}});
  return out;
}

FrontResult FromProto(const v1::FrontReply& r) {
  FrontResult out;
  out.field = r.field();
  out.unit = r.unit();
  out.level = r.level();
  out.y_m = r.y_m();
  out.z_m = r.z_m();
  out.fire_x_m = r.fire_x_m();
  out.downstream = r.downstream();
  out.x_m.assign(r.x_m().begin(), r.x_m().end());
  out.times_s.assign(r.times_s().begin(), r.times_s().end());
  out.values.assign(r.values().begin(), r.values().end());
  for (const auto& f : r.fronts()) {
    out.fronts.push_back({f.time_s(), Optional(f.has_upstream_x_m(), f.upstream_x_m()),
                          Optional(f.has_downstream_x_m(), f.downstream_x_m())});
  }
  for (const auto& a : r.arrivals()) out.arrivals.push_back({a.x_m(), Optional(a.has_time_s(), a.time_s())});
  out.upstream_speed_m_s = Optional(r.has_upstream_speed_m_s(), r.upstream_speed_m_s());
  out.downstream_speed_m_s = Optional(r.has_downstream_speed_m_s(), r.downstream_speed_m_s());
  return out;
}

CompareResult FromProto(const v1::CompareReply& r) {
  CompareResult out;
  for (const auto& c : r.comparisons()) {
    Comparison o;
    o.id = c.id();
    o.quantity = c.quantity();
    o.unit = c.unit();
    o.position_a_m = FromProto(c.position_a_m());
    o.position_b_m = FromProto(c.position_b_m());
    o.baseline_a = c.baseline_a();
    o.baseline_b = c.baseline_b();
    o.peak_a = c.peak_a();
    o.peak_b = c.peak_b();
    o.peak_a_time_s = c.peak_a_time_s();
    o.peak_b_time_s = c.peak_b_time_s();
    o.relative_difference = Optional(c.has_relative_difference(), c.relative_difference());
    o.peak_time_shift_s = c.peak_time_shift_s();
    o.rms_difference = c.rms_difference();
    o.samples = c.samples();
    o.times_s.assign(c.times_s().begin(), c.times_s().end());
    o.values_a.assign(c.values_a().begin(), c.values_a().end());
    o.values_b.assign(c.values_b().begin(), c.values_b().end());
    out.comparisons.push_back(std::move(o));
  }
  for (const auto& q : r.summary()) {
    out.summary.push_back({q.quantity(), q.unit(), q.comparisons(), q.mean_relative_difference(),
                           q.rms_relative_difference(), q.mean_time_shift_s(), q.mean_rms_difference(), q.with_rise()});
  }
  out.ignition_a_s = r.ignition_a_s();
  out.ignition_b_s = r.ignition_b_s();
  out.time_scale = r.time_scale();
  out.length_scale = r.length_scale();
  return out;
}

DifferenceResult FromProto(const v1::DifferenceReply& r) {
  DifferenceResult out;
  out.field = r.field();
  out.unit = r.unit();
  out.grid = FromProto(r.grid());
  out.time_a_s = r.time_a_s();
  out.time_b_s = r.time_b_s();
  out.a.assign(r.a().begin(), r.a().end());
  out.b.assign(r.b().begin(), r.b().end());
  out.difference.assign(r.difference().begin(), r.difference().end());
  out.max_abs_difference = r.max_abs_difference();
  return out;
}

}  // namespace ts::client
