// What a FieldModel reads at one data knot (a time at which some sensor has a sample), prepared once
// and kept for the next query that meets the same knot: the live temperature samples (and, for the
// pile method, the interpolator built from them) and each measured group's samples with the IDW
// interpolator that spreads them. Route doses and departure sweeps meet the same knots again and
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
#include <mutex>
#include <optional>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/core/idw_interpolation.h"
#include "ts/core/interpolation.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::core::internal {

// The measured groups that can replace derived values, in FieldModel's order.
enum class MeasuredGroup { kO2, kCo, kCo2, kSmoke };
inline constexpr std::size_t kMeasuredGroups = 4;

// Live samples of a group at t; smoke is expressed as the extinction coefficient.
std::vector<PointSample> MeasuredSamples(const Experiment& e, MeasuredGroup g, double t);

// The classic Shepard options the measured spreads use (field_model.h), kept as documented
// whatever the defaults of "idw" become.
InterpolationOptions ClassicShepard();

struct KnotInstant {
  std::vector<PointSample> temperature;  // SamplesAt(temperature): every sensor with a value at t
  Status temperature_live;               // LiveSamples' verdict on them
  std::optional<PileInterpolator> pile;  // for the pile method, when temperature_live is OK
  struct Measured {
    std::vector<PointSample> samples;    // MeasuredSamples(g, t)
    std::optional<IdwInterpolator> idw;  // the spreading interpolator, when one could be made
  };
  std::array<Measured, kMeasuredGroups> measured;
};

// Prepares the knot at t_s: what the cache stores (pure).
std::shared_ptr<const KnotInstant> PrepareKnot(const Experiment& e, double t_s, InterpolationMethod method,
                                               const InterpolationOptions& options);

class KnotInstantCache {
 public:
  // `knots` sorted and distinct (FieldModel's); budget_bytes 0 disables the cache. Borrows `e`.
  KnotInstantCache(const Experiment& e, std::vector<double> knots, InterpolationMethod method,
                   InterpolationOptions options, std::size_t budget_bytes);

  // The knot at exactly t_s, prepared (kept, or now); nullptr when t_s is not a knot, the cache is
  // disabled, or memory ran out (the caller then computes without it).
  std::shared_ptr<const KnotInstant> At(double t_s) const;

  std::size_t slots() const { return slots_.size(); }

 private:
  struct Slot {
    std::mutex mu;
    std::size_t knot = static_cast<std::size_t>(-1);
    std::shared_ptr<const KnotInstant> instant;
  };
  const Experiment* experiment_;
  std::vector<double> knots_;
  InterpolationMethod method_;
  InterpolationOptions options_;
  mutable std::vector<Slot> slots_;  // the cache's state behind a const interface
};

}  // namespace ts::core::internal
