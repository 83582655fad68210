#include "catalog_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "json_writer.h"
#include "text_format.h"

namespace ts::cli {
namespace {

// "calibrated" (the sensors determined the slope), "clamped" (it came out unphysical and was set
// to 0), "default" (no sensor of the quantity read: the [derivation] constants), or
// "default-slope" (sensors, but the slope kept the default: the rise did not vary enough).
std::string_view CalibrationStatus(const core::QuantityCalibration& c) {
  if (!c.has_sensors || c.whole.samples == 0) return "default";
  if (c.whole.slope_clamped) return "clamped";
  return c.whole.slope_fitted ? "calibrated" : "default-slope";
}

void FitJson(JsonWriter& w, const core::CorrelationFit& f) {
  w.BeginObject().Key("intercept").Number(f.correlation.intercept).Key("slope").Number(f.correlation.slope);
  w.Key("along_x_per_m").Number(f.correlation.along_x).Key("x_ref_m").Number(f.correlation.x_ref_m);
  w.Key("slope_fitted").Bool(f.slope_fitted).Key("along_x_fitted").Bool(f.along_x_fitted);
  w.Key("slope_clamped").Bool(f.slope_clamped).Key("samples").Int(static_cast<long long>(f.samples));
  w.Key("rms_residual").Number(f.rms_residual).Key("value_spread").Number(f.value_spread);
}

void CalibrationJson(JsonWriter& w, const std::vector<core::QuantityCalibration>& calibration) {
  w.Key("calibration").BeginArray();
  for (const auto& c : calibration) {
    w.BeginObject().Key("quantity").String(core::MeasuredQuantityName(c.quantity));
    w.Key("unit").String(core::MeasuredQuantityUnit(c.quantity)).Key("slope_unit").String(core::SlopeUnit(c.quantity));
    w.Key("has_sensors").Bool(c.has_sensors).Key("status").String(CalibrationStatus(c));
    w.Key("default").BeginObject().Key("intercept").Number(c.default_correlation.intercept);
    w.Key("slope").Number(c.default_correlation.slope).EndObject();
    w.Key("whole");
    FitJson(w, c.whole);
    w.EndObject().Key("windows").BeginArray();
    for (const auto& win : c.windows) {
      FitJson(w, win.fit);
      w.Key("t_begin_s").Number(win.t_begin_s).Key("t_end_s").Number(win.t_end_s).EndObject();
    }
    w.EndArray().Key("residual_radius_m");
    std::isfinite(c.residual_radius_m) ? w.Number(c.residual_radius_m) : w.Null();  // null: everywhere
    w.Key("residual_loo_rms").Number(c.residual_loo_rms);
    w.Key("residual_loo_samples").Int(static_cast<long long>(c.residual_loo_samples)).EndObject();
  }
  w.EndArray();
}

void CalibrationText(const std::vector<core::QuantityCalibration>& calibration, std::ostream& out) {
  if (calibration.empty()) return;
  out << "  correlations value = intercept + slope * basis (+ along_x * (x - x_ref)); basis dT, or dT/T for "
         "extinction\n";
  for (const auto& c : calibration) {
    const std::string unit(core::MeasuredQuantityUnit(c.quantity)), slope_unit(core::SlopeUnit(c.quantity));
    const std::string_view status = CalibrationStatus(c);
    out << "    " << core::MeasuredQuantityName(c.quantity) << ": " << status << ", slope "
        << Fixed(c.whole.correlation.slope, 5) << " " << slope_unit;
    if (status == "default") {
      out << " (the [derivation] constants: no sensor of it)\n";
      continue;
    }
    out << " (default " << Fixed(c.default_correlation.slope, 5) << "), intercept "
        << Fixed(c.whole.correlation.intercept, 4) << " " << unit << ", along x "
        << Fixed(c.whole.correlation.along_x, 5) << " " << unit << "/m, RMS residual "
        << Fixed(c.whole.rms_residual, 4) << " " << unit << " of a spread " << Fixed(c.whole.value_spread, 4) << ", "
        << c.whole.samples << " samples";
    if (c.whole.slope_clamped) out << "; the fitted slope had the unphysical sign and was set to 0";
    if (!c.windows.empty()) {
      double lo = c.windows.front().fit.correlation.slope, hi = lo;
      for (const auto& w : c.windows) {
        lo = std::min(lo, w.fit.correlation.slope);
        hi = std::max(hi, w.fit.correlation.slope);
      }
      out << "; " << c.windows.size() << " time windows, slope " << Fixed(lo, 5) << " to " << Fixed(hi, 5);
    }
    out << "; residuals reach "
        << (std::isfinite(c.residual_radius_m) ? Fixed(c.residual_radius_m, 2) + " m" : std::string("everywhere"));
    if (c.residual_loo_samples > 0)
      out << " (leave-one-out RMS " << Fixed(c.residual_loo_rms, 4) << " " << unit << ", " << c.residual_loo_samples
          << " predictions)";
    out << "\n";
  }
}

void WriteInfoJson(const ExperimentDescription& d, std::ostream& out) {
  const auto& i = d.info;
  JsonWriter w;
  w.BeginObject();
  w.Key("name").String(i.name).Key("title").String(i.title).Key("description").String(i.description);
  w.Key("source").String(i.source).Key("scale").String(i.scale).Key("scale_factor").Number(i.scale_factor);
  w.Key("tunnel").BeginObject().Key("length_m").Number(i.tunnel.length_m).Key("width_m").Number(i.tunnel.width_m);
  w.Key("height_m").Number(i.tunnel.height_m).Key("cross_section").String(i.tunnel.cross_section).EndObject();
  w.Key("fire").BeginObject().Key("base_centre_m").BeginArray().Number(i.fire.base_centre.x);
  w.Number(i.fire.base_centre.y).Number(i.fire.base_centre.z).EndArray();
  w.Key("size_m").BeginArray().Number(i.fire.size_m.x).Number(i.fire.size_m.y).Number(i.fire.size_m.z).EndArray();
  w.Key("peak_hrr_kw");
  i.fire.peak_hrr_kw ? w.Number(*i.fire.peak_hrr_kw) : w.Null();
  w.EndObject();
  w.Key("ventilation").BeginObject().Key("kind").String(i.ventilation.kind).Key("velocity_m_s");
  i.ventilation.velocity_m_s ? w.Number(*i.ventilation.velocity_m_s) : w.Null();
  w.Key("direction").String(i.ventilation.direction).EndObject();
  w.Key("thresholds").BeginObject().Key("fire_temperature_c").Number(i.thresholds.fire_temperature_c);
  w.Key("visibility_factor").Number(i.thresholds.visibility_factor);
  w.Key("max_visibility_m").Number(i.thresholds.max_visibility_m).EndObject();
  w.Key("ranges").BeginObject();
  for (const auto& [k, r] : i.ranges) w.Key(k).BeginArray().Number(r.min).Number(r.max).EndArray();
  w.EndObject().Key("derivation").BeginObject();
  for (const auto& [k, v] : i.derivation) w.Key(k).Number(v);
  w.EndObject();
  w.Key("sensor_count").Int(static_cast<long long>(d.sensors.size()));
  w.Key("sensors").BeginArray();
  for (const auto& s : d.sensors) {
    w.BeginObject().Key("id").String(s.id).Key("kind").String(s.kind);
    w.Key("quantity").String(s.quantity).Key("unit").String(s.unit);
    w.Key("position_m").BeginArray().Number(s.position.x).Number(s.position.y).Number(s.position.z).EndArray();
    w.Key("sample_count").Int(static_cast<long long>(s.sample_count));
    w.Key("missing_count").Int(static_cast<long long>(s.missing_count)).EndObject();
  }
  w.EndArray();
  w.Key("signals").BeginArray();
  for (const auto& s : d.signals) w.String(s);
  w.EndArray();
  CalibrationJson(w, d.calibration);
  w.EndObject();
  out << w.str() << "\n";
}

void WriteInfoText(const ExperimentDescription& d, std::ostream& out) {
  const auto& i = d.info;
  out << i.name << ": " << i.title << "\n";
  out << "  scale        " << i.scale << (i.scale == "model" ? " 1:" + Fixed(i.scale_factor, 0) : "") << "\n";
  out << "  tunnel       " << Fixed(i.tunnel.length_m) << " x " << Fixed(i.tunnel.width_m) << " x "
      << Fixed(i.tunnel.height_m) << " m (length x width x height)\n";
  out << "  fire         base centre (" << Fixed(i.fire.base_centre.x) << ", " << Fixed(i.fire.base_centre.y) << ", "
      << Fixed(i.fire.base_centre.z) << ") m, size " << Fixed(i.fire.size_m.x) << " x " << Fixed(i.fire.size_m.y)
      << " x " << Fixed(i.fire.size_m.z) << " m";
  // Model fires are kilowatts: "0.0 MW" would say there is none.
  if (i.fire.peak_hrr_kw) {
    const double kw = *i.fire.peak_hrr_kw;
    out << ", peak " << (kw < 1000 ? Fixed(kw, kw < 10 ? 2 : 1) + " kW" : Fixed(kw / 1000.0, 1) + " MW");
  }
  out << "\n  ventilation  " << i.ventilation.kind << " " << i.ventilation.direction;
  if (i.ventilation.velocity_m_s) out << " " << Fixed(*i.ventilation.velocity_m_s) << " m/s";
  out << "\n  thresholds   fire " << Fixed(i.thresholds.fire_temperature_c, 0) << " C, visibility factor "
      << Fixed(i.thresholds.visibility_factor, 1) << ", max visibility " << Fixed(i.thresholds.max_visibility_m, 0)
      << " m\n";
  std::map<std::string, int> per_kind;
  for (const auto& s : d.sensors) ++per_kind[s.kind];
  out << "  sensors      " << d.sensors.size() << " (";
  bool first = true;
  for (const auto& [k, n] : per_kind) {
    out << (first ? "" : ", ") << n << " " << k;
    first = false;
  }
  out << ")\n";
  if (!d.signals.empty()) {
    out << "  signals     ";
    for (const auto& s : d.signals) out << " " << s;
    out << "\n";
  }
  CalibrationText(d.calibration, out);
  char line[256];
  std::snprintf(line, sizeof line, "  %-20s %-18s %-22s %9s %9s %9s %8s\n", "ID", "KIND", "QUANTITY", "X_M", "Y_M",
                "Z_M", "SAMPLES");
  out << line;
  for (const auto& s : d.sensors) {
    std::snprintf(line, sizeof line, "  %-20s %-18s %-22s %9.3f %9.3f %9.3f %8zu\n", s.id.c_str(), s.kind.c_str(),
                  s.quantity.c_str(), s.position.x, s.position.y, s.position.z, s.sample_count);
    out << line;
  }
}

}  // namespace

void PrintList(const std::vector<store::ExperimentSummary>& list, const std::string& where, bool json,
               std::ostream& out) {
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiments").BeginArray();
    for (const auto& e : list) {
      w.BeginObject();
      w.Key("name").String(e.name).Key("title").String(e.title).Key("scale").String(e.scale);
      w.Key("sensor_count").Int(e.sensor_count).Key("start_time_s").Number(e.start_time_s);
      w.Key("end_time_s").Number(e.end_time_s).Key("imported_at_unix_s").Int(e.imported_at_unix_s);
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return;
  }
  if (list.empty()) {
    out << "no experiments " << where << "\n";
    return;
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-6s %8s %10s %10s  %s\n", "NAME", "SCALE", "SENSORS", "START_S", "END_S",
                "TITLE");
  out << line;
  for (const auto& e : list) {
    std::snprintf(line, sizeof line, "%-28s %-6s %8d %10.1f %10.1f  %s\n", e.name.c_str(), e.scale.c_str(),
                  e.sensor_count, e.start_time_s, e.end_time_s, e.title.c_str());
    out << line;
  }
}

void PrintInfo(const ExperimentDescription& description, bool json, std::ostream& out) {
  if (json)
    WriteInfoJson(description, out);
  else
    WriteInfoText(description, out);
}

}  // namespace ts::cli
