#include "calibration_text.h"

#include <fmt/format.h>

#include <cmath>

namespace ts::viewer {

std::string QuantityLabel(std::string_view quantity) {
  if (quantity == "o2") return "O2";
  if (quantity == "co") return "CO";
  if (quantity == "co2") return "CO2";
  return std::string(quantity);
}

std::string ShortNumber(double value) {
  const double a = std::abs(value);
  if (!std::isfinite(value)) return fmt::format("{:g}", value);
  if (a == 0 || a >= 100) return fmt::format("{:.0f}", value);
  if (a >= 1e-4 && a < 1e6) return fmt::format("{:.3g}", value);
  return fmt::format("{:.2e}", value);
}

std::string CalibrationLine(const client::QuantityCalibration& c) {
  const std::string name = QuantityLabel(c.quantity) + ": ";
  if (!c.has_sensors) {
    return name + "default constants (no " + (c.quantity == "extinction" ? "smoke meter" : "analyser") + ")";
  }
  const client::CorrelationFit& w = c.whole;
  const std::string rms = "RMS residual " + ShortNumber(w.rms_residual) + " " + c.unit;
  if (!w.slope_fitted) {
    return name + "default slope " + ShortNumber(c.default_fit.slope) + " " + c.slope_unit +
           " kept (too few samples: " + std::to_string(w.samples) + "), " + rms;
  }
  return name + "calibrated " + ShortNumber(w.slope) + " " + c.slope_unit + " (default " +
         ShortNumber(c.default_fit.slope) + ")" + (w.slope_clamped ? ", clamped" : "") + ", " + rms;
}

std::vector<std::string> CalibrationLines(const client::ExperimentMetadata& metadata) {
  std::vector<std::string> lines;
  lines.reserve(metadata.calibration.size());
  for (const client::QuantityCalibration& c : metadata.calibration) lines.push_back(CalibrationLine(c));
  return lines;
}

}  // namespace ts::viewer
