#include "ts/core/gas_calibration.h"

#include <algorithm>
#include <cmath>

namespace ts::core {
namespace {

constexpr double kCelsiusToKelvin = 273.15;
// The temperature rise at which the default slope is read off the derivation (exactly linear there).
constexpr double kProbeRiseK = 100.0;

// +1 where the quantity rises with temperature, -1 for O2 (consumed).
double SlopeSign(MeasuredQuantity q) { return q == MeasuredQuantity::kO2 ? -1.0 : 1.0; }

struct Sums {
  double n = 0, u = 0, x = 0, m = 0;  // means
  double uu = 0, xx = 0, ux = 0, um = 0, xm = 0, mm = 0;  // centred sums
};

Sums Centred(std::span<const TrendSample> samples) {
  Sums s;
  for (const auto& p : samples) {
    if (!std::isfinite(p.basis) || !std::isfinite(p.x_m) || !std::isfinite(p.value)) continue;
    s.n += 1;
    s.u += p.basis;
    s.x += p.x_m;
    s.m += p.value;
  }
  if (s.n == 0) return s;
  s.u /= s.n;
  s.x /= s.n;
  s.m /= s.n;
  for (const auto& p : samples) {
    if (!std::isfinite(p.basis) || !std::isfinite(p.x_m) || !std::isfinite(p.value)) continue;
    const double du = p.basis - s.u, dx = p.x_m - s.x, dm = p.value - s.m;
    s.uu += du * du;
    s.xx += dx * dx;
    s.ux += du * dx;
    s.um += du * dm;
    s.xm += dx * dm;
    s.mm += dm * dm;
  }
  return s;
}

}  // namespace

std::string_view MeasuredQuantityName(MeasuredQuantity q) {
  switch (q) {
    case MeasuredQuantity::kO2: return "o2";
    case MeasuredQuantity::kCo: return "co";
    case MeasuredQuantity::kCo2: return "co2";
    case MeasuredQuantity::kSmoke: return "extinction";
  }
  return "";
}

std::string_view MeasuredQuantityUnit(MeasuredQuantity q) {
  switch (q) {
    case MeasuredQuantity::kO2:
    case MeasuredQuantity::kCo2: return "%";
    case MeasuredQuantity::kCo: return "ppm";
    case MeasuredQuantity::kSmoke: return "1/m";
  }
  return "";
}

std::string_view SlopeUnit(MeasuredQuantity q) {
  switch (q) {
    case MeasuredQuantity::kO2:
    case MeasuredQuantity::kCo2: return "%/K";
    case MeasuredQuantity::kCo: return "ppm/K";
    case MeasuredQuantity::kSmoke: return "1/m";
  }
  return "";
}

double CorrelationBasis(MeasuredQuantity q, double temperature_c, const DerivationParams& p) {
  if (!std::isfinite(temperature_c)) return 0;
  const double rise = std::max(0.0, temperature_c - p.ambient_temperature_c);
  if (q != MeasuredQuantity::kSmoke) return rise;
  return rise / std::max(temperature_c + kCelsiusToKelvin, 1.0);
}

Correlation DefaultCorrelation(MeasuredQuantity q, const DerivationParams& p) {
  // Read off the one derivation (derivation.cpp) at a rise where it is exactly linear in the basis.
  const double t = p.ambient_temperature_c + kProbeRiseK;
  const DerivedAir hot = DeriveFromTemperature(t, p);
  const double basis = CorrelationBasis(q, t, p);
  Correlation c;
  switch (q) {
    case MeasuredQuantity::kO2: c = {p.ambient_o2_pct, (hot.o2_pct - p.ambient_o2_pct) / basis}; break;
    case MeasuredQuantity::kCo: c = {0, hot.co_ppm / basis}; break;
    case MeasuredQuantity::kCo2: c = {p.ambient_co2_pct, (hot.co2_pct - p.ambient_co2_pct) / basis}; break;
    case MeasuredQuantity::kSmoke: c = {0, hot.extinction_per_m / basis}; break;
  }
  return c;
}

FitRules DefaultFitRules(MeasuredQuantity q, double tunnel_length_m) {
  FitRules r;
  r.min_basis_spread = q == MeasuredQuantity::kSmoke ? 1.0 / 300.0 : 1.0;
  r.min_x_spread_m = std::max(1e-3 * tunnel_length_m, 1e-6);
  return r;
}

CorrelationFit FitCorrelation(MeasuredQuantity q, std::span<const TrendSample> samples, const Correlation& prior,
                              const FitRules& rules) {
  CorrelationFit fit;
  fit.correlation = prior;
  const Sums s = Centred(samples);
  if (s.n == 0) return fit;
  fit.samples = static_cast<std::size_t>(s.n);
  fit.value_spread = std::sqrt(s.mm / s.n);
  const bool u_spread = s.uu >= s.n * rules.min_basis_spread * rules.min_basis_spread;
  const bool x_spread = s.xx >= s.n * rules.min_x_spread_m * rules.min_x_spread_m;
  // The basis varies independently of x when what is left of it after x is taken out still spreads.
  const double u_given_x = x_spread ? s.uu - s.ux * s.ux / s.xx : s.uu;
  const bool u_free = u_spread && u_given_x >= 0.01 * s.n * rules.min_basis_spread * rules.min_basis_spread;

  // Prior values of the terms a direction cannot determine, expressed about the samples' own x.
  double b = prior.slope, c = prior.along_x;
  if (u_free && x_spread) {
    const double det = s.uu * s.xx - s.ux * s.ux;
    b = (s.um * s.xx - s.xm * s.ux) / det;
    c = (s.xm * s.uu - s.um * s.ux) / det;
    fit.slope_fitted = fit.along_x_fitted = true;
  } else if (u_free) {  // one station: the slope from the heights, the prior's along-x term
    b = (s.um - c * s.ux) / s.uu;
    fit.slope_fitted = true;
  } else if (x_spread) {  // no independent rise: the prior's slope, along-x from the stations
    c = (s.xm - b * s.ux) / s.xx;
    fit.along_x_fitted = true;
  }
  if (b * SlopeSign(q) < 0) {  // unphysical sign: no temperature dependence, the rest refitted
    b = 0;
    fit.slope_clamped = true;
    fit.slope_fitted = false;
    if (x_spread) {
      c = s.xm / s.xx;
      fit.along_x_fitted = true;
    }
  }
  fit.correlation.slope = b;
  fit.correlation.along_x = c;
  fit.correlation.x_ref_m = s.x;
  fit.correlation.intercept = s.m - b * s.u;
  // Residual sum of squares about the fit, from the centred sums (clamped against rounding).
  const double rss = s.mm - 2 * b * s.um - 2 * c * s.xm + b * b * s.uu + c * c * s.xx + 2 * b * c * s.ux;
  fit.rms_residual = std::sqrt(std::max(0.0, rss) / s.n);
  return fit;
}

const CorrelationFit& QuantityCalibration::At(double t_s) const {
  if (windows.empty()) return whole;
  for (const auto& w : windows)
    if (t_s < w.t_end_s) return w.fit;
  return windows.back().fit;
}

}  // namespace ts::core
