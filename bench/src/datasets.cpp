#include "datasets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "ts/import/bundle.h"
#include "ts/import/fds.h"

namespace ts::bench {

Result<core::Experiment> LoadMemorial(const std::filesystem::path& bundle_dir) {
  return import::ReadBundle(bundle_dir);
}

Result<FdsData> LoadFds(const std::filesystem::path& fds_file, const std::filesystem::path& devc_csv,
                        bool full_lattice) {
  auto fds = import::ReadFds(fds_file, devc_csv, {});
  if (!fds.ok()) return fds.status();
  FdsData out;
  out.full_lattice = full_lattice;
  out.source = fds_file.string() + " + " + devc_csv.string();
  out.experiment.info = fds->experiment.info;
  for (auto& s : fds->experiment.sensors) {
    if (s.id.starts_with("TC_"))
      out.experiment.sensors.push_back(std::move(s));
    else
      out.truth.push_back(std::move(s));
  }
  if (out.experiment.sensors.empty()) return Status::InvalidArgument(fds_file.string() + ": no TC_* thermocouples");
  return out;
}

core::SyntheticFire MemorialLikeFire() {
  core::SyntheticFire f;
  f.tunnel = {853.4, 8.8, 7.9, "rectangular"};
  f.x_fire_m = 616.65;
  f.b_fo_m = std::sqrt(15.3 * 3.6 / std::numbers::pi);
  f.velocity_m_s = 2.2;
  f.q_max_kw = 100'000;
  f.e_total_kj = 1e8;
  f.n = 3;
  f.ambient_c = 20;
  return f;
}

std::vector<core::Vec3> SyntheticLayout() {
  // The Memorial loops (samples/memorial-615b/sensors.csv) and five more stations.
  constexpr double kStations[] = {19.2,  105.2, 210.4, 320.4, 425.6, 470.0, 507.6, 553.2, 585.6, 603.6,
                                  615.2, 627.2, 644.4, 660.0, 681.2, 700.0, 722.8, 760.0, 800.0, 833.6};
  constexpr double kHeights[] = {0.3, 1.2, 2.4, 3.7, 4.8, 5.7, 6.5, 7.0};
  std::vector<core::Vec3> out;
  for (double x : kStations) {
    for (double z : kHeights) out.push_back({x, 0.0, z});
    out.push_back({x, -3.0, 6.5});
    out.push_back({x, 3.0, 6.5});
  }
  return out;
}

core::Experiment SyntheticExperiment(const core::SyntheticFire& fire, double t_s, double noise_k, unsigned seed) {
  core::Experiment e;
  e.info.name = "synthetic";
  e.info.title = "physics.md 4.7 analytic field";
  e.info.tunnel = fire.tunnel;
  // What the metadata of such a test would state: the fire (a square of the equivalent radius's
  // area) with its peak HRR, and the ventilation.
  const double side = fire.b_fo_m * std::sqrt(std::numbers::pi);
  e.info.fire.base_centre = {fire.x_fire_m, 0, 0};
  e.info.fire.size_m = {side, side, 0};
  e.info.fire.peak_hrr_kw = fire.q_max_kw;
  e.info.ventilation = {"longitudinal", fire.velocity_m_s, "+x"};
  e.info.derivation["ambient_temperature_c"] = fire.ambient_c;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_k);
  int n = 0;
  for (const core::Vec3& p : SyntheticLayout()) {
    core::Sensor s;
    s.id = "TC_" + std::to_string(n++);
    s.position = p;
    for (double t : {t_s - 1, t_s, t_s + 1}) {
      s.series.times_s.push_back(t);
      s.series.values.push_back(static_cast<float>(fire.TemperatureC(p, t) + noise(rng)));
    }
    e.sensors.push_back(std::move(s));
  }
  return e;
}

std::vector<std::vector<std::size_t>> TemperaturePiles(const core::Experiment& experiment, double tol_m) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < experiment.sensors.size(); ++i)
    if (experiment.sensors[i].quantity == core::Quantity::kTemperature) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return experiment.sensors[a].position.x < experiment.sensors[b].position.x;
  });
  std::vector<std::vector<std::size_t>> piles;
  for (std::size_t i : order) {
    const double x = experiment.sensors[i].position.x;
    if (piles.empty() || x - experiment.sensors[piles.back().front()].position.x > tol_m) piles.emplace_back();
    piles.back().push_back(i);
  }
  return piles;
}

}  // namespace ts::bench
