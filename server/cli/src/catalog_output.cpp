#include "catalog_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "json_text.h"
#include "json_values.h"
#include "text_format.h"
#include "ts/json.h"
#include "ts/text_pad.h"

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

Json FitJson(const core::CorrelationFit& f) {
  return {{"intercept", f.correlation.intercept},
          {"slope", f.correlation.slope},
          {"along_x_per_m", f.correlation.along_x},
          {"x_ref_m", f.correlation.x_ref_m},
          {"slope_fitted", f.slope_fitted},
          {"along_x_fitted", f.along_x_fitted},
          {"slope_clamped", f.slope_clamped},
          {"samples", static_cast<long long>(f.samples)},
          {"rms_residual", f.rms_residual},
          {"value_spread", f.value_spread}};
}

Json CalibrationJson(const std::vector<core::QuantityCalibration>& calibration) {
  Json list = Json::array();
  for (const auto& c : calibration) {
    Json windows = Json::array();
    for (const auto& win : c.windows) {
      Json window = FitJson(win.fit);
      window["t_begin_s"] = win.t_begin_s;
      window["t_end_s"] = win.t_end_s;
      windows.push_back(std::move(window));
    }
    list.push_back({{"quantity", core::MeasuredQuantityName(c.quantity)},
                    {"unit", core::MeasuredQuantityUnit(c.quantity)},
                    {"slope_unit", core::SlopeUnit(c.quantity)},
                    {"has_sensors", c.has_sensors},
                    {"status", CalibrationStatus(c)},
                    {"default",
                     {{"intercept", c.default_correlation.intercept}, {"slope", c.default_correlation.slope}}},
                    {"whole", FitJson(c.whole)},
                    {"windows", std::move(windows)},
                    {"residual_radius_m", c.residual_radius_m},  // infinite, so null: everywhere
                    {"residual_loo_rms", c.residual_loo_rms},
                    {"residual_loo_samples", static_cast<long long>(c.residual_loo_samples)}});
  }
  return list;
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

// null for an ordinary experiment.
Json LiveJson(const std::optional<LiveRecording>& live) {
  if (!live) return Json();
  return {{"late_window_s", live->late_window_s},
          {"readings_until_s", live->readings.until_s},
          {"readings_rows", live->readings.rows},
          {"signals_until_s", live->signals.until_s},
          {"signals_rows", live->signals.rows}};
}

void WriteInfoJson(const ExperimentDescription& d, std::ostream& out) {
  const auto& i = d.info;
  Json ranges = Json::object(), derivation = Json::object(), sensors = Json::array();
  for (const auto& [k, r] : i.ranges) ranges[k] = Json::array({r.min, r.max});
  for (const auto& [k, v] : i.derivation) derivation[k] = v;
  for (const auto& s : d.sensors) {
    sensors.push_back({{"id", s.id},
                       {"kind", s.kind},
                       {"quantity", s.quantity},
                       {"unit", s.unit},
                       {"position_m", PointJson(s.position)},
                       {"sample_count", static_cast<long long>(s.sample_count)},
                       {"missing_count", static_cast<long long>(s.missing_count)}});
  }
  out << JsonText({{"name", i.name},
                   {"title", i.title},
                   {"description", i.description},
                   {"source", i.source},
                   {"scale", i.scale},
                   {"scale_factor", i.scale_factor},
                   {"tunnel",
                    {{"length_m", i.tunnel.length_m},
                     {"width_m", i.tunnel.width_m},
                     {"height_m", i.tunnel.height_m},
                     {"cross_section", i.tunnel.cross_section}}},
                   {"fire",
                    {{"base_centre_m", PointJson(i.fire.base_centre)},
                     {"size_m", PointJson(i.fire.size_m)},
                     {"peak_hrr_kw", OrNull(i.fire.peak_hrr_kw)},
                     {"ignition_s", OrNull(i.fire.ignition_s)}}},
                   {"ventilation",
                    {{"kind", i.ventilation.kind},
                     {"velocity_m_s", OrNull(i.ventilation.velocity_m_s)},
                     {"direction", i.ventilation.direction}}},
                   {"thresholds",
                    {{"fire_temperature_c", i.thresholds.fire_temperature_c},
                     {"visibility_factor", i.thresholds.visibility_factor},
                     {"max_visibility_m", i.thresholds.max_visibility_m}}},
                   {"ranges", std::move(ranges)},
                   {"derivation", std::move(derivation)},
                   {"sensor_count", static_cast<long long>(d.sensors.size())},
                   {"sensors", std::move(sensors)},
                   {"signals", d.signals},
                   {"calibration", CalibrationJson(d.calibration)},
                   {"live", LiveJson(d.live)}})
      << "\n";
}

void WriteInfoText(const ExperimentDescription& d, std::ostream& out) {
  const auto& i = d.info;
  out << i.name << ": " << i.title << "\n";
  if (d.live) {
    out << "  live         recording: readings up to t = " << Fixed(d.live->readings.until_s, 1) << " s ("
        << d.live->readings.rows << " rows)";
    if (!d.signals.empty())
      out << ", signals up to t = " << Fixed(d.live->signals.until_s, 1) << " s (" << d.live->signals.rows << " rows)";
    out << "; rows may arrive " << Fixed(d.live->late_window_s, 1) << " s late\n";
  }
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
  if (i.fire.ignition_s) out << ", lit at t = " << Fixed(*i.fire.ignition_s, 1) << " s";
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
  out << fmt::format("  {:<20} {:<18} {:<22} {:>9} {:>9} {:>9} {:>8}\n", "ID", "KIND", "QUANTITY", "X_M", "Y_M", "Z_M",
                     "SAMPLES");
  for (const auto& s : d.sensors) {
    out << fmt::format("  {} {} {} {:>9.3f} {:>9.3f} {:>9.3f} {:>8}\n", PadRight(s.id, 20), PadRight(s.kind, 18),
                       PadRight(s.quantity, 22), s.position.x, s.position.y, s.position.z, s.sample_count);
  }
}

}  // namespace

void PrintList(const std::vector<ListedExperiment>& list, const std::string& where, bool json, std::ostream& out) {
  if (json) {
    Json experiments = Json::array();
    for (const auto& e : list) {
      Json entry = SummaryJson(e.summary);
      entry["live"] = e.live;
      experiments.push_back(std::move(entry));
    }
    out << JsonText({{"experiments", std::move(experiments)}}) << "\n";
    return;
  }
  if (list.empty()) {
    out << "no experiments " << where << "\n";
    return;
  }
  out << fmt::format("{:<28} {:<6} {:>8} {:>10} {:>10}  {}\n", "NAME", "SCALE", "SENSORS", "START_S", "END_S", "TITLE");
  for (const auto& [e, live] : list) {
    // A live experiment's END_S is its newest row so far.
    out << fmt::format("{} {} {:>8} {:>10.1f} {:>10.1f}  {}{}\n", PadRight(e.name, 28), PadRight(e.scale, 6),
                       e.sensor_count, e.start_time_s, e.end_time_s, e.title, live ? " (live)" : "");
  }
}

void PrintInfo(const ExperimentDescription& description, bool json, std::ostream& out) {
  if (json)
    WriteInfoJson(description, out);
  else
    WriteInfoText(description, out);
}

}  // namespace ts::cli
