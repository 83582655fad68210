#include "scale_text.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "ts/render/lighting.h"

namespace ts::viewer {
namespace {

std::string Point(const glm::vec3& p, int decimals) {
  return fmt::format("x {:.{}f}  y {:.{}f}  z {:.{}f} m", static_cast<double>(p.x), decimals, static_cast<double>(p.y),
                     decimals, static_cast<double>(p.z), decimals);
}

std::string Size(const std::array<double, 3>& s, int decimals) {
  return fmt::format("{:.{}f} x {:.{}f} x {:.{}f} m", s[0], decimals, s[1], decimals, s[2], decimals);
}

}  // namespace

bool IsModelScale(const client::ExperimentMetadata& m) { return m.scale_factor > 1.0; }

int LengthDecimals(const client::ExperimentMetadata& m) {
  const double h = m.tunnel_size_m[2];
  if (h >= 3.0) return 1;
  if (h >= 0.3) return 2;
  return 3;
}

std::string ScaleLine(const client::ExperimentMetadata& m) {
  if (!IsModelScale(m)) return "";
  return fmt::format("model scale 1:{:g} (Froude): full scale = lengths x {:g}, times x {:.2f}", m.scale_factor,
                     m.scale_factor, std::sqrt(m.scale_factor));
}

std::string TimeLine(const client::ExperimentMetadata& m, double time_s) {
  std::string line = fmt::format("time {:.1f} s  ({:.0f} .. {:.0f} s)", time_s, m.start_time_s, m.end_time_s);
  if (IsModelScale(m)) line += fmt::format("; full scale {:.1f} s", time_s * std::sqrt(m.scale_factor));
  return line;
}

std::string IgnitionLine(const client::ExperimentMetadata& m, double time_s) {
  return fmt::format("{:.1f} s since ignition (at {:.1f} s)", time_s - m.ignition_s, m.ignition_s);
}

std::string HeatReleaseLine(const client::ExperimentMetadata& m, double time_s) {
  const std::optional<double> kw = render::HeatReleaseAt(m.hrr_times_s, m.hrr_kw, time_s);
  if (!kw) return "";
  auto power = [](double v) {
    return std::abs(v) >= 1000 ? fmt::format("{:.1f} MW", v / 1000) : fmt::format("{:.1f} kW", v);
  };
  std::string line = "heat release " + power(*kw) + " (measured)";
  // Froude scaling: heat release goes as the length scale to the power 5/2.
  if (IsModelScale(m)) line += "; full scale " + power(*kw * std::pow(m.scale_factor, 2.5));
  return line;
}

std::string CameraLine(const client::ExperimentMetadata& m, const glm::vec3& camera_m) {
  std::string line = "camera " + Point(camera_m, LengthDecimals(m));
  if (IsModelScale(m)) line += "; full scale " + Point(camera_m * static_cast<float>(m.scale_factor), 1);
  return line;
}

std::string TunnelLine(const client::ExperimentMetadata& m) {
  std::string line = "tunnel " + Size(m.tunnel_size_m, LengthDecimals(m));
  if (IsModelScale(m)) {
    const double n = m.scale_factor;
    line += " (full scale " + Size({m.tunnel_size_m[0] * n, m.tunnel_size_m[1] * n, m.tunnel_size_m[2] * n}, 1) + ")";
  }
  return line;
}

}  // namespace ts::viewer
