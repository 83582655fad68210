#include "knot_instants.h"

#include <algorithm>
#include <cmath>

#include "interpolation_input.h"

namespace ts::core::internal {
namespace {

// A rough upper bound on what one prepared knot holds per sensor: its sample, the pile's or the
// IDW's copy of it and the vectors' slack.
constexpr std::size_t kBytesPerSensor = 6 * sizeof(PointSample);
constexpr std::size_t kBytesPerKnot = 2048;
constexpr std::size_t kMinSlots = 16;
constexpr std::size_t kMaxSlots = 1 << 16;

}  // namespace

std::array<std::shared_ptr<const MeasuredField>, kMeasuredQuantities> PrepareMeasured(
    const Experiment& e, double t_s, const MeasuredContext& context, const std::array<bool, kMeasuredQuantities>& which) {
  std::array<std::shared_ptr<const MeasuredField>, kMeasuredQuantities> out;
  if (!context.calibration) return out;
  auto temperature = SamplesAt(e.sensors, Quantity::kTemperature, t_s);
  std::vector<Vec3> at;
  for (MeasuredQuantity q : kAllMeasuredQuantities) {
    const std::size_t i = static_cast<std::size_t>(q);
    if (!which[i]) continue;
    auto live = LiveSamples(MeasuredSamples(e, q, t_s));
    if (!live.ok()) continue;
    at.clear();
    for (const auto& s : *live) at.push_back(s.position);
    // A sensor whose position the interpolation refuses has no temperature: the instant keeps
    // the correlation alone for that quantity (as with no live sensor).
    auto t_at = InterpolateAt(context.method, temperature, at, context.options, context.cache.get());
    if (!t_at.ok()) continue;
    const QuantityCalibration& cal = (*context.calibration)[i];
    auto field = MeasuredField::Prepare(q, std::move(live).value(), *t_at, cal.At(t_s), cal.residual_radius_m,
                                        context.derivation,
                                        DefaultFitRules(q, e.info.tunnel.length_m), e.info.tunnel.height_m);
    if (field) out[i] = std::make_shared<const MeasuredField>(std::move(*field));
  }
  return out;
}

std::shared_ptr<const KnotInstant> PrepareKnot(const Experiment& e, double t_s, const MeasuredContext& context) {
  auto k = std::make_shared<KnotInstant>();
  k->temperature = SamplesAt(e.sensors, Quantity::kTemperature, t_s);
  auto live = LiveSamples(k->temperature);
  if (!live.ok()) {
    k->temperature_live = live.status();
  } else if (const InterpolationOptions& o = context.options;
             o.pile_x_tolerance_m > 0 && std::isfinite(o.pile_x_tolerance_m) &&
             (context.method == InterpolationMethod::kPile ||
              (context.method == InterpolationMethod::kTrend && o.trend_background == InterpolationMethod::kPile &&
               CheckTrendOptions(o.trend).ok()))) {
    k->pile.emplace(*live, o.pile_x_tolerance_m);
    if (context.method == InterpolationMethod::kTrend) k->flame = FlameTrend::Fit(*live, o.trend);
  }
  if (live.ok()) {
    k->temperature_sites = *live;
    k->temperature_error_rate = std::make_shared<const LazyRate>(
        [sites = *live, method = context.method, options = context.options, h = e.info.tunnel.height_m] {
          return TemperatureErrorRate(method, sites, options, h);
        });
    std::array<bool, kMeasuredQuantities> every;
    every.fill(true);
    k->measured = PrepareMeasured(e, t_s, context, every);  // kept for whichever fields come later
  }
  return k;
}

KnotInstantCache::KnotInstantCache(const Experiment& e, std::vector<double> knots, MeasuredContext context,
                                   std::size_t budget_bytes)
    : experiment_(&e), knots_(std::move(knots)), context_(std::move(context)) {
  if (budget_bytes == 0 || knots_.empty()) return;
  const std::size_t per_knot = kBytesPerKnot + kBytesPerSensor * e.sensors.size();
  const std::size_t fit = budget_bytes / per_knot;
  slots_ = std::vector<Slot>(std::min({std::max(fit, kMinSlots), knots_.size(), kMaxSlots}));
}

std::shared_ptr<const KnotInstant> KnotInstantCache::At(double t_s) const {
  if (slots_.empty()) return nullptr;
  const auto it = std::lower_bound(knots_.begin(), knots_.end(), t_s);
  if (it == knots_.end() || *it != t_s) return nullptr;
  const auto knot = static_cast<std::size_t>(it - knots_.begin());
  Slot& slot = slots_[knot % slots_.size()];
  {
    ts::MutexLock lock(slot.mu);
    if (slot.knot == knot) return slot.instant;
  }
  auto prepared = GuardAllocation([&]() -> Result<std::shared_ptr<const KnotInstant>> {
    return PrepareKnot(*experiment_, t_s, context_);
  });
  if (!prepared.ok()) return nullptr;  // out of memory: the caller computes without the cache
  ts::MutexLock lock(slot.mu);
  slot.knot = knot;
  slot.instant = *prepared;
  return slot.instant;
}

}  // namespace ts::core::internal
