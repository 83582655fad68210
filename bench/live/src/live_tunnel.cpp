#include "live_tunnel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ts::bench {
namespace {

constexpr double kLength = 1000, kWidth = 10, kHeight = 7, kFireX = 300;
constexpr int kHeights = 10;

}  // namespace

LiveTunnel MakeLiveTunnel(const std::string& name, int channels) {
  LiveTunnel t;
  t.name = name;
  t.experiment_toml =
      "format = \"tunnelsight-bundle/1\"\nname = \"" + name +
      "\"\ntitle = \"Live benchmark tunnel\"\ndescription = \"bench/live\"\n"
      "source = \"synthetic\"\nscale = \"full\"\nscale_factor = 1.0\n\n"
      "[tunnel]\nlength_m = 1000.0\nwidth_m = 10.0\nheight_m = 7.0\ncross_section = \"rectangular\"\n\n"
      "[fire]\nx_m = 300.0\ny_m = 0.0\nz_m = 0.0\nsize_m = [4.0, 3.0, 1.0]\npeak_hrr_kw = 30000.0\n"
      "ignition_s = 0.0\n\n[ventilation]\nkind = \"longitudinal\"\nvelocity_m_s = 2.0\ndirection = \"+x\"\n";
  t.sensors_csv = "id,kind,quantity,unit,x_m,y_m,z_m\n";
  const int stations = channels / kHeights;
  const double spacing = kLength / stations;
  for (int s = 0; s < stations; ++s) {
    for (int h = 0; h < kHeights; ++h) {
      const double x = spacing * (s + 0.5), z = 0.35 + (kHeight - 0.7) * h / (kHeights - 1);
      char id[32], row[160];
      std::snprintf(id, sizeof id, "TC_%04d_%d", s, h);
      std::snprintf(row, sizeof row, "%s,thermocouple,temperature,C,%.3f,0.0,%.3f\n", id, x, z);
      t.sensors_csv += row;
      t.columns.push_back(id);
      t.positions.push_back({x, 0.0, z});
    }
  }
  (void)kWidth;
  return t;
}

std::vector<float> ReadingsAt(const LiveTunnel& tunnel, double t_s) {
  const double amplitude = std::min(900.0, 3.0 * t_s);
  std::vector<float> out;
  out.reserve(tunnel.positions.size());
  for (const auto& p : tunnel.positions) {
    out.push_back(
        static_cast<float>(20 + amplitude * std::exp(-std::fabs(p[0] - kFireX) / 60) * std::sqrt(p[2] / kHeight)));
  }
  return out;
}

}  // namespace ts::bench
