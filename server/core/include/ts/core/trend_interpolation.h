// The flame trend of the `trend` interpolation method (issue 14, physics.md 4.9): what the scene's
// metadata says about the fire's own region, which no thermocouple sees, put on top of a plain
// method's field.
//
// The trend is a flame zone over the fire: McCaffrey's centreline excess temperature against
// s / Q^(2/5) (852 K in the continuous flame, 66.5 / s* in the intermittent part, 22.3 s*^(-5/3) in
// the plume, each where it is the smallest: breaks at s* = 0.078 and 0.194, where the branches meet;
// s along the flame axis in m, Q the peak HRR in kW), along an axis that rises from the
// fire's downstream edge (the ventilation sweeps the flame over the burner), tilted from the vertical
// by Thomas's pool-fire correlation, cos(theta) = min(1, 0.7 u*^(-0.49)), u* = |u| / (g m'' D / rho0)^(1/3),
// m'' = Q / (dH_c A) (A and D the fire's area and equivalent diameter, dH_c the experiment's
// [derivation] heat of combustion). Across the axis it is Gaussian, half-width 0.5 Lx cos(theta) +
// 0.5 Lz + 0.1 s, and so along it upstream of the origin; across the tunnel it covers the fire's
// width and falls off beyond it (scale 0.25 Ly + 0.1 s). 10 K is subtracted, so the zone is bounded
// and the excess exactly zero outside it; the field is continuous.
//
// The one fitted parameter, per instant, is the amplitude a in [0, 1]: the largest for which no live
// thermocouple inside the zone reads below T0 + a F (T0 the ambient). The method's value is then
//   max(plain(p), T0 + a F(p))  where a F(p) > 0, and plain(p) elsewhere,
// so the field still equals the measurements at the sensors (where plain does), and a flame that the
// sensors contradict is shrunk or switched off.
//
// Fallback (the plain method alone, with the reason in TrendFit::fallback): no scene given; fewer
// than `min_sensors` live sensors, or all at one station along the tunnel; no peak heat release; no
// fire size, or a fire outside the tunnel; transverse ventilation, or longitudinal ventilation without
// a velocity (natural or no ventilation without a velocity gives a vertical flame); a thermocouple in
// the zone at or below ambient (a = 0); any non-finite step of the fit.
//
// Pure functions of their arguments, thread-safe; no exceptions; finite input gives finite output.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "ts/core/experiment.h"
#include "ts/core/grid.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::core {

// What the metadata knows about the scene: FieldModel::Create fills it from the experiment.
struct TunnelScene {
  bool known = false;  // false: no scene was given (the trend falls back)
  Tunnel tunnel;
  FireSource fire;
  Ventilation ventilation;
  double ambient_c = 20.0;                  // T0, the experiment's [derivation] ambient temperature
  double heat_of_combustion_kj_kg = 12400;  // dH_c, for the fuel mass flux of the tilt
};

// The scene of an experiment, with the ambient and heat of combustion given (its derivation's).
TunnelScene SceneOf(const ExperimentInfo& info, double ambient_c, double heat_of_combustion_kj_kg);

struct TrendOptions {
  TunnelScene scene;
  std::size_t min_sensors = 4;  // fewer live sensors: fall back (>= 1)
  double spread = 0.1;          // growth of the zone's half-widths per metre along the axis (>= 0, <= 1)
};

// kInvalidArgument for options out of their ranges (the scene itself never is: it falls back).
Status CheckTrendOptions(const TrendOptions& options);

// The flame trend fitted to one instant's live samples.
class FlameTrend {
 public:
  // The trend for these live samples (finite values and positions); never fails: a trend that does
  // not apply is inactive and says why. REQUIRES: CheckTrendOptions(options) is OK.
  static FlameTrend Fit(std::span<const PointSample> live, const TrendOptions& options);

  bool active() const { return active_; }
  // Why the trend is inactive ("" when active).
  const std::string& fallback() const { return fallback_; }
  double amplitude() const { return amplitude_; }  // a, in [0, 1]
  double tilt_deg() const { return tilt_rad_ * 57.29577951308232; }

  // a F(p) in K: 0 outside the zone and whenever inactive.
  double ExcessAt(const Vec3& p) const;
  // values[i] = max(values[i], T0 + a F) wherever a F > 0, in the grid's index order (values holds
  // grid.size() floats). Visits only the grid points in the zone's bounding box.
  void Apply(const GridSpec& grid, std::span<float> values) const;
  // The same at points (values[i] belongs to points[i]).
  void Apply(std::span<const Vec3> points, std::span<double> values) const;

 private:
  static FlameTrend Inactive(std::string why);
  double Template(const Vec3& p) const;  // F(p), before the amplitude

  bool active_ = false;
  std::string fallback_;
  double amplitude_ = 0, tilt_rad_ = 0;
  double ambient_c_ = 20;
  // The axis: origin, direction (+1 towards +x, -1 towards -x), sin and cos of the tilt.
  double x0_ = 0, y0_ = 0, z0_ = 0, dir_ = 1, sin_ = 0, cos_ = 1;
  double q_scale_ = 1;  // Q^(2/5), kW^(2/5)
  double base_half_ = 0, half_width_y_ = 0, y_scale_ = 0, spread_ = 0.1;
  double s_max_ = 0;  // beyond it along the axis F is 0
  Vec3 lo_, hi_;      // bounding box of the zone
};

}  // namespace ts::core
