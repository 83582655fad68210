#include "ts/core/correlations.h"

#include <algorithm>
#include <cmath>

namespace ts::core {
namespace {

constexpr double kCapK = 1350.0;

}  // namespace

CeilingMax MaxCeilingExcess(double q, double u, double b_fo, double h_ef, const AmbientAir& a) {
  CeilingMax m;
  m.w_star_m_s = std::cbrt(a.gravity_m_s2 * 0.7 * q / (b_fo * a.density_kg_m3 * a.specific_heat_kj_kg_k * a.temperature_k));
  m.v_prime = u / m.w_star_m_s;
  m.raw_excess_k = m.v_prime <= 0.19 ? 17.5 * std::pow(q, 2.0 / 3.0) / std::pow(h_ef, 5.0 / 3.0)
                                     : q / (u * std::cbrt(b_fo) * std::pow(h_ef, 5.0 / 3.0));
  m.excess_k = std::min(m.raw_excess_k, kCapK);
  return m;
}

double KuriokaMaxCeilingExcess(double q, double u, double h_ef, const AmbientAir& a) {
  const double q_star = DimensionlessHrr(q, h_ef, a);
  const double fr = u * u / (a.gravity_m_s2 * h_ef);
  const double driver = std::pow(q_star, 2.0 / 3.0) / std::cbrt(fr);
  return a.temperature_k * (driver < 1.35 ? 1.77 * std::pow(driver, 6.0 / 5.0) : 2.54);
}

double DimensionlessHrr(double q, double h, const AmbientAir& a) {
  return q / (a.density_kg_m3 * a.specific_heat_kj_kg_k * a.temperature_k * std::sqrt(a.gravity_m_s2) *
              std::pow(h, 2.5));
}

double CriticalVelocity(double q, double h, const AmbientAir& a) {
  const double q_star = DimensionlessHrr(q, h, a);
  const double v_star = q_star <= 0.15 ? 0.81 * std::cbrt(q_star) : 0.43;
  return v_star * std::sqrt(a.gravity_m_s2 * h);
}

double BacklayeringLength(double q, double h, double u, const AmbientAir& a) {
  const double u_c = CriticalVelocity(q, h, a);
  if (u >= u_c) return 0;
  if (u <= 0) return INFINITY;
  const double v_star = u / std::sqrt(a.gravity_m_s2 * h);
  return 18.5 * h * std::log(u_c / std::sqrt(a.gravity_m_s2 * h) / v_star);
}

double CeilingDecay(double x, double h) {
  const double a1 = 0.55;  // the low end of 0.55-0.57, which gives physics.md's sanity values
  const double r = std::max(0.0, x) / h;
  return a1 * std::exp(-0.143 * r) + (1 - a1) * std::exp(-0.024 * r);
}

double VerticalProfile(double z, double floor_value, double ceiling_value, double interface_m, double thickness_m) {
  return floor_value + (ceiling_value - floor_value) * 0.5 * (1 + std::tanh((z - interface_m) / thickness_m));
}

double DesignFireHrr(double t, double q_max, double e_total, double n) {
  if (t <= 0) return 0;
  const double r = std::pow(1 - 1 / n, 1 - n);
  const double k = r * q_max / e_total;
  return q_max * n * r * std::pow(1 - std::exp(-k * t), n - 1) * std::exp(-k * t);
}

double SyntheticFire::TemperatureC(const Vec3& p, double t) const {
  const double h = tunnel.height_m;
  const double dx = p.x - x_fire_m;
  double ceiling_k = 0;
  if (dx >= 0) {
    const double emitted = t - dx / velocity_m_s;  // transport delay
    const double q = DesignFireHrr(emitted, q_max_kw, e_total_kj, n);
    if (q > 0) ceiling_k = MaxCeilingExcess(q, velocity_m_s, b_fo_m, h, air).excess_k * CeilingDecay(dx, h);
  } else {
    const double q = DesignFireHrr(t, q_max_kw, e_total_kj, n);
    const double lb = q > 0 ? BacklayeringLength(q, h, velocity_m_s, air) : 0;
    if (lb > 0 && -dx < lb) {
      const double tip = 1 - (-dx) / lb;  // falls steeply towards the back-layer's tip
      ceiling_k = MaxCeilingExcess(q, velocity_m_s, b_fo_m, h, air).excess_k * tip * tip;
    }
  }
  // Stratified near the fire, mixing downstream: the interface thickens with distance.
  const double thickness = 0.05 * h + 0.002 * std::max(0.0, dx);
  const double floor_k = ceiling_k * std::min(0.6, 0.05 + 0.001 * std::max(0.0, dx));
  return ambient_c + VerticalProfile(p.z, floor_k, ceiling_k, 0.6 * h, thickness);
}

}  // namespace ts::core
