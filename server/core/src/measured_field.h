// One measured quantity (O2, CO, CO2 or smoke) at one instant, defined everywhere by its live
// sensors (private to ts::core; docs/science.md, "Measured quantities"):
//   value(p) = trend(T(p), x) + residual(p),
// the trend the instant's correlation fit (gas_calibration.h) on the local interpolated temperature,
// the residual the sensors' misfit to it spread by the tunnel IDW on plain values (exact at each
// sensor, bounded by the residuals' range) and faded to nothing at the residual radius R from the
// nearest live sensor: residual * max(0, 1 - d / R). R is the calibration's choice (the reach that
// predicts the experiment's own sensors best; infinite: no fading). At a sensor the value is its
// measurement; on uniform, linear-along-x and proportional-to-the-rise fields the residuals vanish
// and the trend is the field.
//
// Also the experiment's calibration over its record (CalibrateExperiment). Immutable once prepared;
// thread-safe. Errors are values.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "error_estimate.h"
#include "ts/core/derivation.h"
#include "ts/core/experiment.h"
#include "ts/core/gas_calibration.h"
#include "ts/core/grid.h"
#include "ts/core/idw_interpolation.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::core::internal {

// Live samples of a quantity at t; smoke as the extinction coefficient (optical density * ln 10).
std::vector<PointSample> MeasuredSamples(const Experiment& e, MeasuredQuantity q, double t);
// Whether the experiment has any sensor of the quantity.
bool HasSensorsOf(const Experiment& e, MeasuredQuantity q);

// The interpolated temperature at points at one instant (the field model's method).
using TemperatureAt = std::function<Result<std::vector<double>>(double t_s, std::span<const Vec3> points)>;

// Fits every quantity that has sensors over the whole record and over windows of it (full-scale
// time about 300 s each, at most 8), from at most 64 instants per window, and chooses its residual
// radius (leaving each sensor out at up to 16 instants). Quantities without sensors carry the
// default correlation.
Calibration CalibrateExperiment(const Experiment& e, const DerivationParams& params, const TemperatureAt& temperature);

class MeasuredField {
 public:
  // `live` are the instant's live samples (LiveSamples'), `temperature` the interpolated temperature
  // at each (same order); `prior` is the fit of the instant's window; `error_length_m` the error
  // estimate's fallback length (error_estimate.h; the tunnel height). nullopt when `live` is empty
  // or the sizes differ.
  static std::optional<MeasuredField> Prepare(MeasuredQuantity q, std::vector<PointSample> live,
                                              std::span<const double> temperature, const CorrelationFit& prior,
                                              double residual_radius_m, const DerivationParams& params,
                                              const FitRules& rules, double error_length_m);

  // Values at `points`, whose interpolated temperatures are `temperature`; out.size() == points.size().
  Status Evaluate(std::span<const Vec3> points, std::span<const float> temperature, std::span<float> out) const;
  // The same on every point of `grid`, in its index order.
  Status Evaluate(const GridSpec& grid, std::span<const float> temperature, std::span<float> out) const;

  const CorrelationFit& fit() const { return fit_; }
  const std::vector<PointSample>& live() const { return live_; }
  // The error estimate's rate (units per metre from the nearest live sensor), leaving each sensor
  // out of the fit and the residuals in turn; computed on first use.
  double error_rate() const { return error_rate_->Get(); }

 private:
  MeasuredField(MeasuredQuantity q, CorrelationFit fit, DerivationParams params, std::vector<PointSample> live,
                std::optional<IdwInterpolator> residual, double residual_radius_m,
                std::shared_ptr<const LazyRate> error_rate)
      : quantity_(q), fit_(fit), params_(params), live_(std::move(live)), residual_(std::move(residual)),
        residual_radius_m_(residual_radius_m), error_rate_(std::move(error_rate)) {}
  float Trend(double temperature_c, double x_m) const;

  MeasuredQuantity quantity_;
  CorrelationFit fit_;
  DerivationParams params_;
  std::vector<PointSample> live_;
  std::optional<IdwInterpolator> residual_;  // none when every residual is negligible
  double residual_radius_m_;                 // R above (infinity: no fading)
  std::shared_ptr<const LazyRate> error_rate_;
};

}  // namespace ts::core::internal
