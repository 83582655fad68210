#include "difference_scale.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ts::viewer {

glm::vec3 DivergingColour(float t) {
  if (std::isnan(t)) return glm::vec3(0.5f);
  static constexpr std::array<glm::vec3, 5> kStops = {
      glm::vec3(0.129f, 0.400f, 0.675f), glm::vec3(0.573f, 0.773f, 0.871f), glm::vec3(0.969f, 0.969f, 0.969f),
      glm::vec3(0.957f, 0.647f, 0.510f), glm::vec3(0.698f, 0.094f, 0.169f)};
  const float s = (std::clamp(t, -1.0f, 1.0f) + 1.0f) * 2.0f;  // 0 .. 4
  const auto i = static_cast<std::size_t>(std::min(3.0f, std::floor(s)));
  return glm::mix(kStops[i], kStops[i + 1], s - static_cast<float>(i));
}

double DifferenceLimit(double max_abs) {
  if (!(max_abs > 0) || !std::isfinite(max_abs)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(max_abs)));
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (step * decade >= max_abs * (1 - 1e-12)) return step * decade;
  }
  return 10 * decade;
}

DifferenceLabel LabelOf(std::string_view field, std::string_view unit) {
  static constexpr std::pair<std::string_view, std::string_view> kSymbols[] = {
      {"temperature", "T"}, {"optical_density", "OD"},
      {"extinction", "K"},  {"visibility", "S"},
      {"o2", "O2"},         {"co", "CO"},
      {"co2", "CO2"},       {"fed", "FED"}};
  DifferenceLabel label{std::string(field), std::string(unit)};
  for (const auto& [name, symbol] : kSymbols) {
    if (field == name) label.symbol = symbol;
  }
  if (unit == "C") label.unit = "\u00b0C";
  return label;
}

std::vector<double> DifferenceTicks(double limit) { return {-limit, -limit / 2, 0.0, limit / 2, limit}; }

std::string TickText(double value) {
  if (value == 0) return "0";
  return fmt::format("{:+g}", value);
}

Result<DifferencePlane> ToDifferencePlane(const client::DifferenceResult& r, char axis) {
  if (axis != 'x' && axis != 'y' && axis != 'z')
    return Status::InvalidArgument(fmt::format("axis '{}' is not x, y or z", axis));
  const client::Grid& g = r.grid;
  const int n[3] = {g.nx, g.ny, g.nz};
  const int a = axis - 'x';
  const int u = a == 0 ? 1 : 0, v = a == 2 ? 1 : 2;
  if (n[a] != 1)
    return Status::InvalidArgument(fmt::format("the difference grid has {} points along its plane's axis", n[a]));
  if (n[u] < 1 || n[v] < 1 || r.difference.size() < g.size()) {
    return Status::InvalidArgument("the difference grid has fewer values than points");
  }
  DifferencePlane plane;
  plane.nu = n[u], plane.nv = n[v];
  plane.u_axis = static_cast<char>('x' + u), plane.v_axis = static_cast<char>('x' + v);
  plane.u0_m = g.origin_m[static_cast<std::size_t>(u)], plane.du_m = g.spacing_m[static_cast<std::size_t>(u)];
  plane.v0_m = g.origin_m[static_cast<std::size_t>(v)], plane.dv_m = g.spacing_m[static_cast<std::size_t>(v)];
  plane.values.resize(static_cast<std::size_t>(plane.nu) * static_cast<std::size_t>(plane.nv));
  for (int iv = 0; iv < plane.nv; ++iv) {
    for (int iu = 0; iu < plane.nu; ++iu) {
      int idx[3] = {0, 0, 0};
      idx[u] = iu, idx[v] = iv;
      const std::size_t at =
          (static_cast<std::size_t>(idx[0]) * static_cast<std::size_t>(g.ny) + static_cast<std::size_t>(idx[1])) *
              static_cast<std::size_t>(g.nz) +
          static_cast<std::size_t>(idx[2]);
      plane.values[static_cast<std::size_t>(iv) * static_cast<std::size_t>(plane.nu) + static_cast<std::size_t>(iu)] =
          r.difference[at];
    }
  }
  return plane;
}

}  // namespace ts::viewer
