#include "scenarios.h"

#include <algorithm>
#include <cmath>

namespace ts::bench {

std::vector<GridSize> GridSizes() { return {{"10k", 100, 10, 10}, {"100k", 250, 20, 20}, {"1M", 625, 40, 40}}; }

core::GridSpec TunnelGrid(const core::Tunnel& tunnel, const GridSize& size) {
  return core::GridSpec::Spanning({0, -tunnel.width_m / 2, 0}, {tunnel.length_m, tunnel.width_m / 2, tunnel.height_m},
                                  size.nx, size.ny, size.nz);
}

Result<core::ScalarField> MemorialExtinction(const core::FieldModel& memorial, double t_s) {
  const core::Tunnel& tunnel = memorial.experiment().info.tunnel;
  const double h = std::min(tunnel.width_m, tunnel.height_m) / 32.0;
  const double x0 = 560;
  auto points = [h](double extent) { return static_cast<int>(std::ceil(extent / h)) + 1; };
  const auto grid = core::GridSpec::Spanning({x0, -tunnel.width_m / 2, 0},
                                             {tunnel.length_m, tunnel.width_m / 2, tunnel.height_m},
                                             points(tunnel.length_m - x0), points(tunnel.width_m), points(tunnel.height_m));
  const core::Field k[] = {core::Field::kExtinction};
  auto field = memorial.OnGrid(t_s, k, grid);
  if (!field.ok()) return field.status();
  return std::move(field->fields[0]);
}

std::vector<core::RayQuery> MemorialRays(const core::Experiment& memorial) {
  const auto& th = memorial.info.thresholds;
  const core::Vec3 directions[] = {{1, 0, 0},      {-1, 0, 0},   {0, 1, 0},     {1, 0.2, 0.05},
                                   {1, -0.3, 0.1}, {-1, 0.1, -0.02}, {0.7, 0.7, 0}, {1, 0, 0.15}};
  std::vector<core::RayQuery> rays;
  for (double x : {600.0, 630.0, 660.0, 700.0, 760.0, 820.0})
    for (double z : {1.6, 3.0, 5.0})
      for (const auto& d : directions) {
        core::RayQuery q;
        q.origin = {x, -1.0, z};
        q.direction = d;
        q.visibility_factor = th.visibility_factor;
        q.max_distance_m = th.max_visibility_m;
        rays.push_back(q);
      }
  return rays;
}

core::RayQuery RayThroughCells(const core::ScalarField& field, int cells, int* crossed) {
  const core::GridSpec& g = field.grid;
  const double len = std::sqrt(1 + 0.1 * 0.1 + 0.05 * 0.05);
  const core::Vec3 u{1 / len, 0.1 / len, 0.05 / len};
  core::RayQuery q;
  q.origin = {g.origin.x + 10.3 * g.spacing.x, g.origin.y + 3.3 * g.spacing.y, g.origin.z + 7.3 * g.spacing.z};
  q.direction = u;
  q.visibility_factor = 1e12;  // never reached: the ray walks every cell up to the cap
  // Plane crossings per metre along u, so the cap gives the wanted number of pieces.
  const double per_m = u.x / g.spacing.x + u.y / g.spacing.y + u.z / g.spacing.z;
  q.max_distance_m = (cells - 0.5) / per_m;
  auto planes = [](double from, double to, double h, double o) {
    return static_cast<int>(std::floor((to - o) / h) - std::floor((from - o) / h));
  };
  const core::Vec3 end{q.origin.x + u.x * q.max_distance_m, q.origin.y + u.y * q.max_distance_m,
                       q.origin.z + u.z * q.max_distance_m};
  *crossed = 1 + planes(q.origin.x, end.x, g.spacing.x, g.origin.x) + planes(q.origin.y, end.y, g.spacing.y, g.origin.y) +
             planes(q.origin.z, end.z, g.spacing.z, g.origin.z);
  return q;
}

core::DoseQuery Route1km() {
  core::DoseQuery q;
  q.route = {{{100, 0, 1.6}, {}}, {{850, 0, 1.6}, {}}, {{600, 0, 1.6}, {}}};
  q.speed_m_s = 1.0;
  q.start_time_s = 300;
  q.max_step_s = 1.0;
  q.max_step_m = 1e9;
  return q;
}

}  // namespace ts::bench

