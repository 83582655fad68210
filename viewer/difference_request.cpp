#include "difference_request.h"

#include <algorithm>
#include <cmath>

namespace ts::viewer {

client::DifferenceRequest MakeDifferenceRequest(const std::string& a, const std::string& b,
                                                const SectionOption& section, double since_ignition_s,
                                                const CompareOptions& compare, const std::array<double, 3>& size_a) {
  client::DifferenceRequest r;
  r.experiment_a = a;
  r.experiment_b = b;
  r.field = section.field;
  r.axis = static_cast<char>('x' + section.axis);
  r.position_m = section.position_m;
  r.since_ignition_s = since_ignition_s;
  r.time_shift_s = compare.time_shift_s;
  r.froude = compare.froude;
  // The plane's free axes: x plane (y, z), y plane (x, z), z plane (x, y).
  const int u = section.axis == 0 ? 1 : 0, v = section.axis == 2 ? 1 : 2;
  const double su = size_a[static_cast<std::size_t>(u)] > 0 ? size_a[static_cast<std::size_t>(u)] : 1;
  const double sv = size_a[static_cast<std::size_t>(v)] > 0 ? size_a[static_cast<std::size_t>(v)] : 1;
  if (section.axis == 0) {
    r.nu = 64;
    r.nv = std::clamp(static_cast<int>(std::lround(64 * sv / su)), 16, 128);
  } else {
    r.nv = 32;
    r.nu = std::clamp(static_cast<int>(std::lround(32 * su / sv)), 32, 400);
  }
  return r;
}

bool DifferenceDue(const std::optional<client::DifferenceRequest>& last, const client::DifferenceRequest& now,
                   double wall_s, double time_step_s) {
  if (!last) return true;
  const bool same_plane = last->experiment_a == now.experiment_a && last->experiment_b == now.experiment_b &&
                          last->field == now.field && last->axis == now.axis && last->position_m == now.position_m &&
                          last->nu == now.nu && last->nv == now.nv && last->time_shift_s == now.time_shift_s &&
                          last->froude == now.froude;
  if (!same_plane) return true;
  return wall_s >= kDifferenceEvery && std::abs(now.since_ignition_s - last->since_ignition_s) > time_step_s;
}

}  // namespace ts::viewer
