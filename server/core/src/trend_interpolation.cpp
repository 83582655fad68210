#include "ts/core/trend_interpolation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "interpolation_input.h"

namespace ts::core {
namespace {

constexpr double kGravity = 9.81;    // m/s2
constexpr double kAirDensity = 1.2;  // kg/m3, rho0 of physics.md 4
constexpr double kFloorK = 10.0;     // subtracted from the template: the zone's edge
constexpr double kFlameK = 852.0;    // McCaffrey's continuous flame, T0 / (2 g) (6.8 / 0.9)^2
// The plume branch 22.3 s*^(-5/3) reaches kFloorK here: (22.3 / 10)^(3/5).
const double kZoneEnd = std::pow(22.3 / kFloorK, 0.6);
constexpr double kGaussCut = 9.0;   // exp(-9) * 852 K < 10 K: zero beyond 3 half-widths
constexpr double kStationM = 1e-3;  // sensors within this in x stand at one station

// McCaffrey (1979) centreline excess temperature against s* = s / Q^(2/5): continuous flame,
// intermittent, plume, each branch where it is the smallest, so that the field is continuous (the
// published breaks at 0.08 and 0.2 become 0.078 and 0.194, where the branches meet).
const double kIntermittentFrom = 66.5 / kFlameK;       // 0.078
const double kPlumeFrom = std::pow(22.3 / 66.5, 1.5);  // 0.194
double McCaffrey(double s_star) {
  if (s_star < kIntermittentFrom) return kFlameK;
  if (s_star < kPlumeFrom) return 66.5 / s_star;
  return 22.3 * std::pow(s_star, -5.0 / 3.0);
}

// Three significant digits, as printf's "%.3g" writes them (std::to_chars with a precision is
// specified to match it): the pure core takes no formatting library for one message.
std::string Short3(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 3).ptr);
}

std::string At(const Vec3& p) { return "(" + Short3(p.x) + " " + Short3(p.y) + " " + Short3(p.z) + ")"; }

// Index range [first, last] of the grid points along one axis within [lo, hi]; empty when first > last.
std::pair<int, int> AxisRange(double origin, double spacing, int n, double lo, double hi) {
  if (n <= 0) return {0, -1};
  if (spacing == 0 || !std::isfinite(spacing)) {
    if (origin >= lo && origin <= hi) return {0, n - 1};
    return {0, -1};
  }
  double a = (lo - origin) / spacing, b = (hi - origin) / spacing;
  if (a > b) std::swap(a, b);
  a = std::clamp(std::ceil(a), -1.0, static_cast<double>(n));
  b = std::clamp(std::floor(b), -1.0, static_cast<double>(n));
  return {std::max(0, static_cast<int>(a)), std::min(n - 1, static_cast<int>(b))};
}

}  // namespace

FlameTrend FlameTrend::Inactive(std::string why) {
  FlameTrend t;
  t.fallback_ = std::move(why);
  return t;
}

TunnelScene SceneOf(const ExperimentInfo& info, double ambient_c, double heat_of_combustion_kj_kg) {
  TunnelScene s;
  s.known = true;
  s.tunnel = info.tunnel;
  s.fire = info.fire;
  s.ventilation = info.ventilation;
  s.ambient_c = ambient_c;
  s.heat_of_combustion_kj_kg = heat_of_combustion_kj_kg;
  return s;
}

Status CheckTrendOptions(const TrendOptions& o) {
  if (o.min_sensors < 1) return Status::InvalidArgument("trend min_sensors must be >= 1");
  if (!(o.spread >= 0 && o.spread <= 1)) return Status::InvalidArgument("trend spread must be in [0, 1]");
  return Status::Ok();
}

FlameTrend FlameTrend::Fit(std::span<const PointSample> live, const TrendOptions& o) {
  const TunnelScene& sc = o.scene;
  if (!sc.known) return Inactive("no scene (tunnel, fire, ventilation) given");
  if (live.size() < o.min_sensors) return Inactive("fewer than " + std::to_string(o.min_sensors) + " live sensors");
  const auto [xmin, xmax] = std::minmax_element(
      live.begin(), live.end(), [](const PointSample& a, const PointSample& b) { return a.position.x < b.position.x; });
  if (!(xmax->position.x - xmin->position.x >= kStationM))
    return Inactive("every live sensor stands at one station along the tunnel");
  const double q = sc.fire.peak_hrr_kw.value_or(0);
  if (!(q > 0 && std::isfinite(q))) return Inactive("no peak heat release given");
  const double lx = sc.fire.size_m.x, ly = sc.fire.size_m.y, lz = std::max(0.0, sc.fire.size_m.z);
  if (!(lx > 0 && ly > 0 && std::isfinite(lx) && std::isfinite(ly) && std::isfinite(lz)))
    return Inactive("no fire size given");
  const Vec3& base = sc.fire.base_centre;
  if (!sc.tunnel.Contains(base, 1e-3)) return Inactive("the fire lies outside the tunnel");
  if (!(std::isfinite(sc.ambient_c))) return Inactive("no finite ambient temperature");

  double u = 0;
  const Ventilation& v = sc.ventilation;
  if (v.kind == "transverse") return Inactive("transverse ventilation: the flame's tilt is not known");
  if (v.velocity_m_s && std::isfinite(*v.velocity_m_s)) {
    u = *v.velocity_m_s;
    if (v.direction == "-x" && u > 0) u = -u;
  } else if (v.kind == "longitudinal") {
    return Inactive("longitudinal ventilation without a velocity");
  }

  FlameTrend t;
  double tilt = 0;
  if (u != 0) {
    const double dh = sc.heat_of_combustion_kj_kg;
    if (!(dh > 0 && std::isfinite(dh))) return Inactive("no heat of combustion for the flame's tilt");
    const double area = lx * ly;
    const double diameter = std::sqrt(4 * area / std::numbers::pi);
    const double mass_flux = q / (dh * area);  // kg/m2/s
    const double u_star = std::abs(u) / std::cbrt(kGravity * mass_flux * diameter / kAirDensity);
    tilt = std::acos(std::min(1.0, 0.7 * std::pow(u_star, -0.49)));  // Thomas (1963)
  }
  t.tilt_rad_ = tilt;
  t.sin_ = std::sin(tilt);
  t.cos_ = std::cos(tilt);
  t.dir_ = u < 0 ? -1.0 : 1.0;
  t.x0_ = base.x + t.dir_ * lx / 2;  // the downstream edge
  t.y0_ = base.y;
  t.z0_ = base.z;
  t.q_scale_ = std::pow(q, 0.4);
  t.s_max_ = kZoneEnd * t.q_scale_;
  t.base_half_ = std::max(0.5 * lx * t.cos_ + 0.5 * lz, 1e-6);
  t.half_width_y_ = 0.5 * ly;
  t.y_scale_ = 0.25 * ly;
  t.spread_ = o.spread;
  t.ambient_c_ = sc.ambient_c;
  // Bounding box: s in [-3 base_half, s_max], |n| <= 3 half-widths at s_max.
  const double n_max = 3 * (t.base_half_ + t.spread_ * t.s_max_);
  double rx_lo = INFINITY, rx_hi = -INFINITY, rz_lo = INFINITY, rz_hi = -INFINITY;
  for (double s : {-3 * t.base_half_, t.s_max_}) {
    for (double n : {-n_max, n_max}) {
      const double rx = s * t.sin_ + n * t.cos_, rz = s * t.cos_ - n * t.sin_;
      rx_lo = std::min(rx_lo, rx);
      rx_hi = std::max(rx_hi, rx);
      rz_lo = std::min(rz_lo, rz);
      rz_hi = std::max(rz_hi, rz);
    }
  }
  const double y_reach = t.half_width_y_ + 3 * (t.y_scale_ + t.spread_ * t.s_max_);
  const double xa = t.x0_ + t.dir_ * rx_lo, xb = t.x0_ + t.dir_ * rx_hi;
  t.lo_ = {std::min(xa, xb), t.y0_ - y_reach, t.z0_ + rz_lo};
  t.hi_ = {std::max(xa, xb), t.y0_ + y_reach, t.z0_ + rz_hi};
  for (double c : {t.tilt_rad_, t.q_scale_, t.s_max_, t.lo_.x, t.lo_.y, t.lo_.z, t.hi_.x, t.hi_.y, t.hi_.z})
    if (!std::isfinite(c)) return Inactive("the flame trend's fit is not finite");

  // The amplitude: the largest a <= 1 that no live sensor in the zone reads below.
  double a = 1;
  const PointSample* limiting = nullptr;
  for (const PointSample& s : live) {
    const double f = t.Template(s.position);
    if (f <= 0) continue;
    const double r = (s.value - t.ambient_c_) / f;
    if (r < a) {
      a = r;
      limiting = &s;
    }
  }
  if (!std::isfinite(a)) return Inactive("the flame trend's fit is not finite");
  if (a <= 0)
    return Inactive("the thermocouple at " + At(limiting->position) + " in the flame zone reads at or below ambient");
  t.amplitude_ = a;
  t.active_ = true;
  return t;
}

double FlameTrend::Template(const Vec3& p) const {
  const double rx = dir_ * (p.x - x0_), rz = p.z - z0_;
  const double s = rx * sin_ + rz * cos_;
  if (s > s_max_) return 0;
  const double along = std::max(s, 0.0);
  const double bn = base_half_ + spread_ * along;
  const double n = rx * cos_ - rz * sin_;
  const double ey = std::max(0.0, std::abs(p.y - y0_) - half_width_y_) / (y_scale_ + spread_ * along);
  const double up = std::min(s, 0.0) / bn;  // upstream of the origin, Gaussian along the axis too
  const double e = (n / bn) * (n / bn) + ey * ey + up * up;
  if (!(e < kGaussCut)) return 0;
  return std::max(0.0, McCaffrey(along / q_scale_) * std::exp(-e) - kFloorK);
}

double FlameTrend::ExcessAt(const Vec3& p) const {
  if (!active_) return 0;
  if (p.x < lo_.x || p.x > hi_.x || p.y < lo_.y || p.y > hi_.y || p.z < lo_.z || p.z > hi_.z) return 0;
  return amplitude_ * Template(p);
}

void FlameTrend::Apply(const GridSpec& g, std::span<float> values) const {
  if (!active_ || values.size() != g.size()) return;
  const auto [i0, i1] = AxisRange(g.origin.x, g.spacing.x, g.nx, lo_.x, hi_.x);
  const auto [j0, j1] = AxisRange(g.origin.y, g.spacing.y, g.ny, lo_.y, hi_.y);
  const auto [k0, k1] = AxisRange(g.origin.z, g.spacing.z, g.nz, lo_.z, hi_.z);
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j)
      for (int k = k0; k <= k1; ++k) {
        const double e = ExcessAt(g.Point(i, j, k));
        if (e <= 0) continue;
        float& v = values[g.Index(i, j, k)];
        v = std::max(v, internal::ToFieldValue(ambient_c_ + e));
      }
}

void FlameTrend::Apply(std::span<const Vec3> points, std::span<double> values) const {
  if (!active_) return;
  const std::size_t n = std::min(points.size(), values.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double e = ExcessAt(points[i]);
    if (e > 0) values[i] = std::max(values[i], ambient_c_ + e);
  }
}

}  // namespace ts::core
