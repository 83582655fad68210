// The temperature correlations of the measured quantities (O2, CO, CO2 and smoke), calibrated to an
// experiment's own sensors (docs/science.md, "Measured quantities").
//
// Each quantity is modelled as a trend
//   value = intercept + slope * basis(T) + along_x * (x - x_ref),
// basis(T) = dT = max(0, T - T0) for the gases and dT / T (T in kelvin) for the extinction
// coefficient: the forms of physics.md 3.2, whose slope the default [derivation] constants give.
// A fit takes the measured values with the temperature at each sensor and solves for what the
// samples determine: the slope where the basis varies independently of x, the along-x term where
// the sensors span more than one station, the intercept always. What they do not determine keeps
// the prior's value (an instant's prior is its time window's fit; a window's prior is the default
// correlation). A slope of the wrong sign (O2 rising with temperature, CO falling) is clamped to 0
// and flagged. Uniform, linear-along-x and proportional-to-the-rise fields are fitted exactly.
//
// Pure functions on plain values; thread-safe; finite output for finite input (non-finite samples
// are skipped).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "ts/core/derivation.h"

namespace ts::core {

// The measured groups, in this order everywhere; smoke is expressed as the extinction coefficient
// (optical density sensors are converted, K = ln 10 * D).
enum class MeasuredQuantity { kO2, kCo, kCo2, kSmoke };
inline constexpr std::size_t kMeasuredQuantities = 4;
inline constexpr std::array kAllMeasuredQuantities{MeasuredQuantity::kO2, MeasuredQuantity::kCo,
                                                   MeasuredQuantity::kCo2, MeasuredQuantity::kSmoke};

// "o2", "co", "co2", "extinction".
std::string_view MeasuredQuantityName(MeasuredQuantity q);
// "%", "ppm", "%", "1/m".
std::string_view MeasuredQuantityUnit(MeasuredQuantity q);
// The unit of the slope: "%/K", "ppm/K", "%/K", "1/m" (per unit of dT/T).
std::string_view SlopeUnit(MeasuredQuantity q);

// The correlation's variable at a gas temperature: dT (K) for the gases, dT / T for smoke; 0 at or
// below ambient and for NaN.
double CorrelationBasis(MeasuredQuantity q, double temperature_c, const DerivationParams& params);

struct Correlation {
  double intercept = 0;
  double slope = 0;       // per unit of the basis
  double along_x = 0;     // per metre along the tunnel
  double x_ref_m = 0;
  double Value(double basis, double x_m) const { return intercept + slope * basis + along_x * (x_m - x_ref_m); }
};

// The correlation the [derivation] constants give (physics.md 3.2, linear part): ambient intercept,
// the default slope, no along-x term.
Correlation DefaultCorrelation(MeasuredQuantity q, const DerivationParams& params);

struct TrendSample {
  double basis = 0;
  double x_m = 0;
  double value = 0;
};

// What decides that a direction is determined by the samples.
struct FitRules {
  double min_basis_spread = 1.0;  // standard deviation of the basis (K, or dT/T for smoke)
  double min_x_spread_m = 1.0;    // standard deviation of the sensors' x
};
// Rules scaled to a quantity and a tunnel: 1 K of dT (1/300 of dT/T), 0.1 % of the length.
FitRules DefaultFitRules(MeasuredQuantity q, double tunnel_length_m);

struct CorrelationFit {
  Correlation correlation;
  bool slope_fitted = false;    // the samples determined the slope (else the prior's, or 0 if clamped)
  bool along_x_fitted = false;  // the samples determined the along-x term
  bool slope_clamped = false;   // the fitted slope had the wrong sign and was set to 0
  std::size_t samples = 0;      // finite samples used
  double rms_residual = 0;      // of the samples about the fit, in the quantity's unit
  double value_spread = 0;      // standard deviation of the samples' values
};

// Least squares of value on (1, basis, x) as described above. No finite sample: the prior, with
// samples = 0.
CorrelationFit FitCorrelation(MeasuredQuantity q, std::span<const TrendSample> samples, const Correlation& prior,
                              const FitRules& rules);

// The calibration of one quantity over an experiment: the whole record, and windows of it whose
// fits are the priors of the instants in them (a ventilation change between windows is followed).
struct TimedFit {
  double t_begin_s = 0, t_end_s = 0;
  CorrelationFit fit;
};
struct QuantityCalibration {
  MeasuredQuantity quantity = MeasuredQuantity::kCo;
  bool has_sensors = false;            // the experiment has sensors of this quantity
  Correlation default_correlation;     // what [derivation] gives
  CorrelationFit whole;                // over the whole record (the default's when no sensor)
  std::vector<TimedFit> windows;       // in time order, covering the record; empty when no sensor
  // How far the sensors' residuals about the trend reach (measured_field.h): the candidate that
  // predicted the experiment's own sensors best when each was left out (infinity: everywhere; the
  // tunnel height when too few sensors to tell), with that prediction's RMS error and count.
  double residual_radius_m = 0;
  double residual_loo_rms = 0;
  std::size_t residual_loo_samples = 0;
  // The fit whose window holds t (the nearest window outside the record); `whole` when no windows.
  const CorrelationFit& At(double t_s) const;
};
using Calibration = std::array<QuantityCalibration, kMeasuredQuantities>;

}  // namespace ts::core
