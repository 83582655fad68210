#include "ts/service/convert.h"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "request_fields.h"
#include "ts/core/derivation.h"
#include "ts/proto/framing.h"
#include "ts/service/metadata.h"

namespace ts::service {
namespace {

bool Finite(const core::Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string FloatBytes(const std::vector<float>& values) {
  std::string out(values.size() * sizeof(float), '\0');
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out.data(), values.data(), out.size());
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto u = std::bit_cast<std::uint32_t>(values[i]);
      for (int b = 0; b < 4; ++b) out[i * 4 + static_cast<std::size_t>(b)] = static_cast<char>((u >> (8 * b)) & 0xff);
    }
  }
  return out;
}

// Room left in one message for everything but the field values (grid, names, envelope).
constexpr std::size_t kFrameOverheadBytes = std::size_t{1} << 20;

}  // namespace

v1::ExperimentEntry ToProto(const store::ExperimentSummary& s) {
  v1::ExperimentEntry e;
  e.set_name(s.name);
  e.set_title(s.title);
  e.set_scale(s.scale);
  e.set_sensor_count(s.sensor_count);
  e.set_start_time_s(s.start_time_s);
  e.set_end_time_s(s.end_time_s);
  e.set_imported_at_unix_s(s.imported_at_unix_s);
  e.set_ignition_s(s.ignition_s);
  e.set_live(s.live);
  return e;
}

namespace {

void ToProto(const core::CorrelationFit& fit, double t_begin_s, double t_end_s, v1::CorrelationFit* out) {
  out->set_intercept(fit.correlation.intercept);
  out->set_slope(fit.correlation.slope);
  out->set_along_x(fit.correlation.along_x);
  out->set_x_ref_m(fit.correlation.x_ref_m);
  out->set_slope_fitted(fit.slope_fitted);
  out->set_along_x_fitted(fit.along_x_fitted);
  out->set_slope_clamped(fit.slope_clamped);
  out->set_samples(static_cast<std::int64_t>(fit.samples));
  out->set_rms_residual(fit.rms_residual);
  out->set_value_spread(fit.value_spread);
  out->set_t_begin_s(t_begin_s);
  out->set_t_end_s(t_end_s);
}

}  // namespace

void ToProto(const core::QuantityCalibration& c, const core::Range& record, v1::QuantityCalibration* out) {
  out->set_quantity(std::string(core::MeasuredQuantityName(c.quantity)));
  out->set_unit(std::string(core::MeasuredQuantityUnit(c.quantity)));
  out->set_slope_unit(std::string(core::SlopeUnit(c.quantity)));
  out->set_has_sensors(c.has_sensors);
  core::CorrelationFit defaults;
  defaults.correlation = c.default_correlation;
  ToProto(defaults, record.min, record.max, out->mutable_default_fit());
  ToProto(c.whole, record.min, record.max, out->mutable_whole());
  for (const core::TimedFit& w : c.windows) ToProto(w.fit, w.t_begin_s, w.t_end_s, out->add_windows());
  out->set_residual_radius_m(c.residual_radius_m);
  out->set_residual_loo_rms(c.residual_loo_rms);
  out->set_residual_loo_samples(static_cast<std::int64_t>(c.residual_loo_samples));
}

v1::GetMetadataReply ToMetadataReply(const core::Experiment& experiment, const core::Calibration* calibration) {
  const core::ExperimentInfo& info = experiment.info;
  v1::GetMetadataReply r;
  r.set_name(info.name);
  r.set_title(info.title);
  r.set_description(info.description);
  r.set_source(info.source);
  r.set_scale(info.scale);
  r.set_scale_factor(info.scale_factor);
  const auto ambient = info.derivation.find("ambient_temperature_c");
  r.set_ambient_temperature_c(ambient != info.derivation.end() ? ambient->second
                                                               : core::DerivationParams{}.ambient_temperature_c);
  r.mutable_tunnel()->set_length_m(info.tunnel.length_m);
  r.mutable_tunnel()->set_width_m(info.tunnel.width_m);
  r.mutable_tunnel()->set_height_m(info.tunnel.height_m);
  r.mutable_tunnel()->set_cross_section(info.tunnel.cross_section);
  ToVec(info.fire.base_centre, r.mutable_fire()->mutable_base_centre_m());
  ToVec(info.fire.size_m, r.mutable_fire()->mutable_size_m());
  if (info.fire.peak_hrr_kw) r.mutable_fire()->set_peak_hrr_kw(*info.fire.peak_hrr_kw);
  for (const core::Signal& signal : experiment.signals) {
    if (signal.name != "hrr_kw") continue;
    r.mutable_fire()->mutable_hrr_times_s()->Add(signal.series.times_s.begin(), signal.series.times_s.end());
    r.mutable_fire()->mutable_hrr_kw()->Add(signal.series.values.begin(), signal.series.values.end());
  }
  r.mutable_ventilation()->set_kind(info.ventilation.kind);
  if (info.ventilation.velocity_m_s) r.mutable_ventilation()->set_velocity_m_s(*info.ventilation.velocity_m_s);
  r.mutable_ventilation()->set_direction(info.ventilation.direction);
  r.mutable_thresholds()->set_fire_temperature_c(info.thresholds.fire_temperature_c);
  r.mutable_thresholds()->set_visibility_factor(info.thresholds.visibility_factor);
  r.mutable_thresholds()->set_max_visibility_m(info.thresholds.max_visibility_m);
  for (const auto& [name, range] : info.ranges) {
    v1::Range& out = (*r.mutable_ranges())[name];
    out.set_min(range.min);
    out.set_max(range.max);
  }
  const core::Range span = core::RecordSpan(experiment);
  r.set_start_time_s(span.min);
  r.set_ignition_s(core::IgnitionTime(experiment));
  r.set_end_time_s(span.max);
  for (double t : KeyframeTimes(experiment)) r.add_keyframe_times_s(t);
  for (const core::Sensor& s : experiment.sensors) {
    v1::SensorInfo* out = r.add_sensors();
    out->set_id(s.id);
    out->set_kind(std::string(core::KindName(s.kind)));
    out->set_quantity(std::string(core::QuantityName(s.quantity)));
    out->set_unit(std::string(core::UnitOf(s.quantity)));
    ToVec(s.position, out->mutable_position_m());
    out->set_sample_count(static_cast<std::int32_t>(s.series.values.size()));
    std::int32_t missing = 0;
    for (float v : s.series.values) missing += std::isnan(v) ? 1 : 0;
    out->set_missing_count(missing);
  }
  r.mutable_derivation()->insert(info.derivation.begin(), info.derivation.end());
  for (const core::Signal& signal : experiment.signals) r.add_signals(signal.name);
  if (calibration)
    for (const core::QuantityCalibration& c : *calibration) ToProto(c, span, r.add_calibration());
  return r;
}

namespace {

// A whole count held in a double, written without exponent or decimals ("6000000").
std::string FormatCount(double n) { return fmt::format("{:.0f}", n); }

}  // namespace

Result<FrameSpec> ToFrameSpec(const v1::GetFrameRequest& request, const core::Tunnel& tunnel, std::size_t max_cells) {
  FrameSpec spec;
  if (!std::isfinite(request.time_s()))
    return Status::InvalidArgument("time_s must be a finite number of seconds", "time_s");
  spec.time_s = request.time_s();

  auto fields = CheckFields({request.fields().begin(), request.fields().end()});
  if (!fields.ok()) return fields.status();
  spec.fields = std::move(fields).value();

  const struct {
    const char* name;
    std::int32_t n;
  } dims[] = {{"nx", request.nx()}, {"ny", request.ny()}, {"nz", request.nz()}};
  for (const auto& d : dims) {
    if (d.n < 1)
      return Status::InvalidArgument(std::string(d.name) + " must be at least 1 (got " + std::to_string(d.n) + ")",
                                     d.name);
  }
  // In double: three int32 factors cannot overflow it (an integer product could wrap to a small
  // number and pass), and every value at or below the limit is exact.
  const double cells = static_cast<double>(request.nx()) * request.ny() * request.nz();
  if (cells > static_cast<double>(max_cells)) {
    const auto* largest = &dims[0];
    for (const auto& d : dims) largest = d.n > largest->n ? &d : largest;
    return Status::ResourceExhausted("nx*ny*nz = " + std::to_string(request.nx()) + "*" + std::to_string(request.ny()) +
                                         "*" + std::to_string(request.nz()) + " = " + FormatCount(cells) +
                                         " cells exceeds the limit of " + std::to_string(max_cells),
                                     largest->name);
  }
  if (cells * static_cast<double>(spec.fields.size() * sizeof(float)) >
      static_cast<double>(proto::kMaxMessageBytes - kFrameOverheadBytes)) {
    return Status::ResourceExhausted(std::to_string(spec.fields.size()) + " fields of " + FormatCount(cells) +
                                         " cells do not fit in one message; ask for "
                                         "fewer fields or cells",
                                     "fields");
  }

  core::Vec3 lo{0, -tunnel.width_m / 2, 0};
  core::Vec3 hi{tunnel.length_m, tunnel.width_m / 2, tunnel.height_m};
  if (request.has_region()) {
    lo = FromVec(request.region().lo_m());
    hi = FromVec(request.region().hi_m());
    if (!Finite(lo) || !Finite(hi)) return Status::InvalidArgument("region corners must be finite", "region");
    const struct {
      const char* axis;
      double lo, hi;
    } axes[] = {{"x", lo.x, hi.x}, {"y", lo.y, hi.y}, {"z", lo.z, hi.z}};
    for (const auto& a : axes) {
      if (a.lo > a.hi) {
        return Status::InvalidArgument(std::string("region lo exceeds hi on ") + a.axis + " (" + std::to_string(a.lo) +
                                           " > " + std::to_string(a.hi) + ")",
                                       "region");
      }
    }
  }
  spec.grid = core::GridSpec::Spanning(lo, hi, request.nx(), request.ny(), request.nz());
  return spec;
}

v1::GetFrameReply ToFrameReply(const Frame& frame) {
  v1::GetFrameReply r;
  r.set_time_s(frame.time_s);
  ToVec(frame.grid.origin, r.mutable_origin_m());
  ToVec(frame.grid.spacing, r.mutable_spacing_m());
  r.set_nx(frame.grid.nx);
  r.set_ny(frame.grid.ny);
  r.set_nz(frame.grid.nz);
  for (const FieldValues& f : frame.fields) {
    v1::FieldData* out = r.add_fields();
    out->set_name(f.name);
    out->set_values(FloatBytes(f.values));
  }
  return r;
}

}  // namespace ts::service
