// What a FieldModel reads at one data knot (a time at which some sensor has a sample), prepared once
// and kept for the next query that meets the same knot: the live temperature samples (and, for the
// pile method, the interpolator built from them) and each measured quantity's field at the knot
// (measured_field.h: its fit and residual interpolator). Route doses and departure sweeps meet the same knots again and
// again; sampling every sensor's series and building the interpolators was most of their time.
// Private to ts::core.
//
// The cache is direct-mapped (a knot goes to slot knot % slots) and bounded: the slot count is chosen
// so that the prepared knots take at most about `budget_bytes`. Thread-safe: a slot's lock is held
// only to read or replace a shared pointer; preparation runs outside it, so two threads may prepare
// the same knot at once (both results are equal; one is kept). Prepared knots are immutable.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "error_estimate.h"
#include "measured_field.h"
#include "ts/core/experiment.h"
#include "ts/core/gas_calibration.h"
#include "ts/core/interpolation.h"
#include "ts/core/pile_interpolation.h"
#include "ts/core/trend_interpolation.h"
#include "ts/mutex.h"
#include "ts/status.h"

namespace ts::core::internal {

// What preparing a knot's measured fields needs besides the experiment: how the temperature is
// interpolated, the calibration whose windows are the fits' priors, and the derivation constants.
struct MeasuredContext {
  InterpolationMethod method = InterpolationMethod::kPile;
  InterpolationOptions options;
  std::shared_ptr<InterpolationCache> cache;  // may be null
  std::shared_ptr<const Calibration> calibration;
  DerivationParams derivation;
};

// The field at t of each measured quantity `which` marks (null where no sample is live, or not
// asked for), its fit's prior the calibration's window at t, on the temperature interpolated at
// the sensors.
std::array<std::shared_ptr<const MeasuredField>, kMeasuredQuantities> PrepareMeasured(
    const Experiment& e, double t_s, const MeasuredContext& context, const std::array<bool, kMeasuredQuantities>& which);

struct KnotInstant {
  std::vector<PointSample> temperature;  // SamplesAt(temperature): every sensor with a value at t
  Status temperature_live;               // LiveSamples' verdict on them
  // For the pile method, and for trend over pile, when temperature_live is OK: the interpolator
  // built from the live samples, and trend's flame fitted to them.
  std::optional<PileInterpolator> pile;
  std::optional<FlameTrend> flame;
  std::vector<PointSample> temperature_sites;  // the live ones, when temperature_live is OK
  std::shared_ptr<const LazyRate> temperature_error_rate;  // error_estimate.h, when live
  std::array<std::shared_ptr<const MeasuredField>, kMeasuredQuantities> measured;  // PrepareMeasured
};

// Prepares the knot at t_s: what the cache stores (pure).
std::shared_ptr<const KnotInstant> PrepareKnot(const Experiment& e, double t_s, const MeasuredContext& context);

class KnotInstantCache {
 public:
  // `knots` sorted and distinct (FieldModel's); budget_bytes 0 disables the cache. Borrows `e`.
  KnotInstantCache(const Experiment& e, std::vector<double> knots, MeasuredContext context, std::size_t budget_bytes);

  // The knot at exactly t_s, prepared (kept, or now); nullptr when t_s is not a knot, the cache is
  // disabled, or memory ran out (the caller then computes without it).
  std::shared_ptr<const KnotInstant> At(double t_s) const;

  std::size_t slots() const { return slots_.size(); }

 private:
  struct Slot {
    ts::Mutex mu;
    std::size_t knot GUARDED_BY(mu) = static_cast<std::size_t>(-1);
    std::shared_ptr<const KnotInstant> instant GUARDED_BY(mu);
  };
  const Experiment* experiment_;
  std::vector<double> knots_;
  MeasuredContext context_;
  mutable std::vector<Slot> slots_;  // the cache's state behind a const interface
};

}  // namespace ts::core::internal
