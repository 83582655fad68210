#include "knot_instants.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "interpolation_input.h"

namespace ts::core::internal {
namespace {

// A rough upper bound on what one prepared knot holds per sensor: its sample, the pile's or the
// IDW's copy of it and the vectors' slack.
constexpr std::size_t kBytesPerSensor = 4 * sizeof(PointSample);
constexpr std::size_t kBytesPerKnot = 2048;
constexpr std::size_t kMinSlots = 16;
constexpr std::size_t kMaxSlots = 1 << 16;

}  // namespace

std::vector<PointSample> MeasuredSamples(const Experiment& e, MeasuredGroup g, double t) {
  switch (g) {
    case MeasuredGroup::kO2: return SamplesAt(e.sensors, Quantity::kO2, t);
    case MeasuredGroup::kCo: return SamplesAt(e.sensors, Quantity::kCo, t);
    case MeasuredGroup::kCo2: return SamplesAt(e.sensors, Quantity::kCo2, t);
    case MeasuredGroup::kSmoke: {
      auto k = SamplesAt(e.sensors, Quantity::kExtinctionCoefficient, t);
      for (auto s : SamplesAt(e.sensors, Quantity::kOpticalDensity, t)) {
        s.value *= std::numbers::ln10;
        k.push_back(s);
      }
      return k;
    }
  }
  return {};
}

InterpolationOptions ClassicShepard() {
  InterpolationOptions o;
  o.idw = ClassicShepardOptions();
  return o;
}

std::shared_ptr<const KnotInstant> PrepareKnot(const Experiment& e, double t_s, InterpolationMethod method,
                                               const InterpolationOptions& options) {
  auto k = std::make_shared<KnotInstant>();
  k->temperature = SamplesAt(e.sensors, Quantity::kTemperature, t_s);
  auto live = LiveSamples(k->temperature);
  if (!live.ok()) {
    k->temperature_live = live.status();
  } else if (method == InterpolationMethod::kPile && options.pile_x_tolerance_m > 0 &&
             std::isfinite(options.pile_x_tolerance_m)) {
    k->pile.emplace(*live, options.pile_x_tolerance_m);
  }
  const IdwOptions shepard = ClassicShepard().idw;
  for (std::size_t g = 0; g < kMeasuredGroups; ++g) {
    KnotInstant::Measured& m = k->measured[g];
    m.samples = MeasuredSamples(e, static_cast<MeasuredGroup>(g), t_s);
    if (m.samples.empty()) continue;
    auto measured_live = LiveSamples(m.samples);
    if (!measured_live.ok()) continue;
    auto idw = IdwInterpolator::Create(*measured_live, shepard);
    if (idw.ok()) m.idw.emplace(std::move(idw).value());
  }
  return k;
}

KnotInstantCache::KnotInstantCache(const Experiment& e, std::vector<double> knots, InterpolationMethod method,
                                   InterpolationOptions options, std::size_t budget_bytes)
    : experiment_(&e), knots_(std::move(knots)), method_(method), options_(options) {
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
    std::lock_guard lock(slot.mu);
    if (slot.knot == knot) return slot.instant;
  }
  auto prepared = GuardAllocation([&]() -> Result<std::shared_ptr<const KnotInstant>> {
    return PrepareKnot(*experiment_, t_s, method_, options_);
  });
  if (!prepared.ok()) return nullptr;  // out of memory: the caller computes without the cache
  std::lock_guard lock(slot.mu);
  slot.knot = knot;
  slot.instant = *prepared;
  return slot.instant;
}

}  // namespace ts::core::internal
