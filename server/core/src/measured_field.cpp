#include "measured_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "interpolation_input.h"

namespace ts::core::internal {
namespace {

constexpr double kWindowFullScaleS = 300.0;
constexpr std::size_t kMaxWindows = 8;
constexpr std::size_t kInstantsPerWindow = 64;

bool Measures(const Sensor& s, MeasuredQuantity q) {
  switch (q) {
    case MeasuredQuantity::kO2: return s.quantity == Quantity::kO2;
    case MeasuredQuantity::kCo: return s.quantity == Quantity::kCo;
    case MeasuredQuantity::kCo2: return s.quantity == Quantity::kCo2;
    case MeasuredQuantity::kSmoke:
      return s.quantity == Quantity::kExtinctionCoefficient || s.quantity == Quantity::kOpticalDensity;
  }
  return false;
}

// The sorted, distinct sample times of the quantity's sensors.
std::vector<double> KnotsOf(const Experiment& e, MeasuredQuantity q) {
  std::vector<double> knots;
  for (const auto& s : e.sensors)
    if (Measures(s, q)) knots.insert(knots.end(), s.series.times_s.begin(), s.series.times_s.end());
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  return knots;
}

// At most `n` of `knots[begin, end)`, evenly strided.
std::vector<double> Thinned(std::span<const double> knots, std::size_t n) {
  if (knots.size() <= n) return {knots.begin(), knots.end()};
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(knots[i * (knots.size() - 1) / (n - 1)]);
  return out;
}

// One instant's live samples of a quantity with their trend samples (basis from the temperature).
struct InstantSamples {
  std::vector<PointSample> live;
  std::vector<TrendSample> trend;
};

std::optional<InstantSamples> SamplesOfInstant(const Experiment& e, MeasuredQuantity q, const DerivationParams& params,
                                               const TemperatureAt& temperature, double t) {
  auto live = LiveSamples(MeasuredSamples(e, q, t));
  if (!live.ok()) return std::nullopt;
  std::vector<Vec3> at;
  for (const auto& s : *live) at.push_back(s.position);
  auto temps = temperature(t, at);
  if (!temps.ok()) return std::nullopt;
  InstantSamples out{std::move(live).value(), {}};
  for (std::size_t i = 0; i < out.live.size(); ++i)
    out.trend.push_back({CorrelationBasis(q, (*temps)[i], params), out.live[i].position.x, out.live[i].value});
  return out;
}

// The trend samples of the quantity at the given instants (SamplesOfInstant's, together).
std::vector<TrendSample> TrendSamples(const Experiment& e, MeasuredQuantity q, const DerivationParams& params,
                                      const TemperatureAt& temperature, std::span<const double> instants) {
  std::vector<TrendSample> out;
  for (double t : instants)
    if (const auto instant = SamplesOfInstant(e, q, params, temperature, t))
      out.insert(out.end(), instant->trend.begin(), instant->trend.end());
  return out;
}

// The residual spreading: the tunnel IDW on plain values (a residual carried along a vertical
// gradient below a station's lowest analyser overshoots: docs/science.md).
IdwOptions ResidualOptions() {
  IdwOptions o;
  o.vertical_gradients = false;
  return o;
}

// The residual interpolator of `live` about `c` (none when every residual is negligible).
std::optional<IdwInterpolator> ResidualsAbout(const Correlation& c, std::span<const PointSample> live,
                                              std::span<const TrendSample> trend) {
  std::vector<PointSample> residuals(live.begin(), live.end());
  double largest = 0, scale = 0;
  for (std::size_t i = 0; i < live.size(); ++i) {
    residuals[i].value = live[i].value - c.Value(trend[i].basis, trend[i].x_m);
    largest = std::max(largest, std::abs(residuals[i].value));
    scale = std::max(scale, std::abs(live[i].value));
  }
  // Residuals below the float resolution of the values change nothing a field can show.
  if (!(largest > 1e-7 * std::max(scale, 1e-30))) return std::nullopt;
  auto idw = IdwInterpolator::Create(residuals, ResidualOptions());
  if (!idw.ok()) return std::nullopt;
  return std::move(idw).value();
}

// How much of the spread residual applies at distance d from the nearest live sensor.
double Reach(double d, double radius_m) {
  if (!std::isfinite(radius_m)) return 1.0;
  return std::max(0.0, 1.0 - d / std::max(radius_m, 1e-9));
}

double Distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

// What predicting live[left_out] from live[kept] gives: the refitted trend at each, the kept
// residuals spread there (before the reach), and the distance to the nearest kept sensor.
struct LeftOutParts {
  std::vector<double> trend, residual, distance;
};

LeftOutParts PredictParts(MeasuredQuantity q, std::span<const PointSample> live, std::span<const TrendSample> trend,
                          const Correlation& prior, const FitRules& rules, std::span<const std::size_t> left_out,
                          std::span<const std::size_t> kept) {
  std::vector<TrendSample> kept_trend;
  std::vector<PointSample> kept_live;
  for (std::size_t j : kept) {
    kept_trend.push_back(trend[j]);
    kept_live.push_back(live[j]);
  }
  const Correlation c = FitCorrelation(q, kept_trend, prior, rules).correlation;
  LeftOutParts parts;
  std::vector<Vec3> at;
  for (std::size_t i : left_out) {
    parts.trend.push_back(c.Value(trend[i].basis, trend[i].x_m));
    at.push_back(live[i].position);
    double d = std::numeric_limits<double>::infinity();
    for (const auto& k : kept_live) d = std::min(d, Distance(live[i].position, k.position));
    parts.distance.push_back(d);
  }
  parts.residual.assign(left_out.size(), 0.0);
  if (const auto residual = ResidualsAbout(c, kept_live, kept_trend)) {
    auto r = residual->Evaluate(at);
    if (r.ok()) parts.residual = std::move(r).value();
  }
  return parts;
}

// The residual radius that predicts the experiment's own sensors best, leaving each out in turn
// at up to kRadiusInstants instants: candidates from a twentieth of the tunnel height to everywhere.
// With fewer than three live sensors at every instant: the tunnel height.
constexpr std::size_t kRadiusInstants = 16;
constexpr std::size_t kRadiusLeftOut = 24;
constexpr double kRadiusCandidates[] = {0.05, 0.25, 0.5, 1, 2, 4};

void ChooseResidualRadius(const Experiment& e, MeasuredQuantity q, const DerivationParams& params,
                          const TemperatureAt& temperature, const std::vector<double>& knots, QuantityCalibration& c) {
  const double h = std::max(e.info.tunnel.height_m, 1e-6);
  std::vector<double> radii;
  for (double f : kRadiusCandidates) radii.push_back(f * h);
  radii.push_back(std::numeric_limits<double>::infinity());
  std::vector<double> sse(radii.size(), 0.0);
  std::size_t used = 0;
  const FitRules rules = DefaultFitRules(q, e.info.tunnel.length_m);
  for (double t : Thinned(knots, kRadiusInstants)) {
    const auto instant = SamplesOfInstant(e, q, params, temperature, t);
    if (!instant || instant->live.size() < 3) continue;
    const std::size_t n = instant->live.size(), tries = std::min(n, kRadiusLeftOut);
    const Correlation prior = c.At(t).correlation;
    std::vector<std::size_t> kept;
    for (std::size_t k = 0; k < tries; ++k) {
      const std::size_t i = k * n / tries;
      kept.clear();
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) kept.push_back(j);
      const std::size_t left[] = {i};
      const LeftOutParts parts = PredictParts(q, instant->live, instant->trend, prior, rules, left, kept);
      for (std::size_t r = 0; r < radii.size(); ++r) {
        const double e_i = parts.trend[0] + parts.residual[0] * Reach(parts.distance[0], radii[r]) - instant->live[i].value;
        sse[r] += e_i * e_i;
      }
      ++used;
    }
  }
  c.residual_radius_m = h;
  if (used == 0) return;
  // The smallest error wins; a tie (residuals that vanish) goes to the widest reach.
  std::size_t best = radii.size() - 1;
  for (std::size_t r = radii.size(); r-- > 0;)
    if (sse[r] < sse[best] * (1 - 1e-9)) best = r;
  c.residual_radius_m = radii[best];
  c.residual_loo_rms = std::sqrt(sse[best] / static_cast<double>(used));
  c.residual_loo_samples = used;
}

}  // namespace

std::vector<PointSample> MeasuredSamples(const Experiment& e, MeasuredQuantity q, double t) {
  switch (q) {
    case MeasuredQuantity::kO2: return SamplesAt(e.sensors, Quantity::kO2, t);
    case MeasuredQuantity::kCo: return SamplesAt(e.sensors, Quantity::kCo, t);
    case MeasuredQuantity::kCo2: return SamplesAt(e.sensors, Quantity::kCo2, t);
    case MeasuredQuantity::kSmoke: {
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

bool HasSensorsOf(const Experiment& e, MeasuredQuantity q) {
  return std::any_of(e.sensors.begin(), e.sensors.end(), [q](const Sensor& s) { return Measures(s, q); });
}

Calibration CalibrateExperiment(const Experiment& e, const DerivationParams& params, const TemperatureAt& temperature) {
  Calibration out;
  const double full_scale = e.info.scale == "model" ? std::sqrt(std::max(e.info.scale_factor, 1.0)) : 1.0;
  for (MeasuredQuantity q : kAllMeasuredQuantities) {
    QuantityCalibration& c = out[static_cast<std::size_t>(q)];
    c.quantity = q;
    c.default_correlation = DefaultCorrelation(q, params);
    c.whole.correlation = c.default_correlation;
    c.has_sensors = HasSensorsOf(e, q);
    if (!c.has_sensors) continue;
    const std::vector<double> knots = KnotsOf(e, q);
    if (knots.empty()) continue;
    const FitRules rules = DefaultFitRules(q, e.info.tunnel.length_m);
    const double span_s = (knots.back() - knots.front()) * full_scale;
    const std::size_t windows =
        std::clamp<std::size_t>(static_cast<std::size_t>(span_s / kWindowFullScaleS), 1, kMaxWindows);
    // Window w holds the knots in [edge(w), edge(w+1)); the last one also the final knot.
    auto edge = [&](std::size_t w) {
      return knots.front() + (knots.back() - knots.front()) * static_cast<double>(w) / static_cast<double>(windows);
    };
    std::vector<std::vector<TrendSample>> per_window(windows);
    std::vector<TrendSample> all;
    for (std::size_t w = 0; w < windows; ++w) {
      const auto lo = std::lower_bound(knots.begin(), knots.end(), edge(w));
      const auto hi = w + 1 == windows ? knots.end() : std::lower_bound(knots.begin(), knots.end(), edge(w + 1));
      per_window[w] = TrendSamples(e, q, params, temperature, Thinned({lo, hi}, kInstantsPerWindow));
      all.insert(all.end(), per_window[w].begin(), per_window[w].end());
    }
    c.whole = FitCorrelation(q, all, c.default_correlation, rules);
    for (std::size_t w = 0; w < windows; ++w) {
      TimedFit tf;
      tf.t_begin_s = edge(w);
      tf.t_end_s = w + 1 == windows ? knots.back() : edge(w + 1);
      tf.fit = FitCorrelation(q, per_window[w], c.whole.correlation, rules);
      c.windows.push_back(tf);
    }
    ChooseResidualRadius(e, q, params, temperature, knots, c);
  }
  return out;
}

std::optional<MeasuredField> MeasuredField::Prepare(MeasuredQuantity q, std::vector<PointSample> live,
                                                    std::span<const double> temperature, const CorrelationFit& prior,
                                                    double residual_radius_m, const DerivationParams& params,
                                                    const FitRules& rules, double error_length_m) {
  if (live.empty() || temperature.size() != live.size()) return std::nullopt;
  std::vector<TrendSample> trend;
  for (std::size_t i = 0; i < live.size(); ++i)
    trend.push_back({CorrelationBasis(q, temperature[i], params), live[i].position.x, live[i].value});
  const CorrelationFit fit = FitCorrelation(q, trend, prior.correlation, rules);
  auto error_rate = std::make_shared<const LazyRate>(
      [q, live, trend, prior = prior.correlation, rules, error_length_m, residual_radius_m] {
        return LeaveOneOutRate(
            live,
            [&](std::span<const std::size_t> left_out, std::span<const std::size_t> kept) {
              const LeftOutParts parts = PredictParts(q, live, trend, prior, rules, left_out, kept);
              std::vector<double> predicted(left_out.size());
              for (std::size_t m = 0; m < left_out.size(); ++m)
                predicted[m] = parts.trend[m] + parts.residual[m] * Reach(parts.distance[m], residual_radius_m);
              return predicted;
            },
            error_length_m);
      });
  auto residual = ResidualsAbout(fit.correlation, live, trend);
  return MeasuredField(q, fit, params, std::move(live), std::move(residual), residual_radius_m,
                       std::move(error_rate));
}

float MeasuredField::Trend(double temperature_c, double x_m) const {
  return ToFieldValue(fit_.correlation.Value(CorrelationBasis(quantity_, temperature_c, params_), x_m));
}

Status MeasuredField::Evaluate(std::span<const Vec3> points, std::span<const float> temperature,
                               std::span<float> out) const {
  if (points.size() != temperature.size() || out.size() != points.size())
    return Status::InvalidArgument("measured field: sizes differ");
  std::fill(out.begin(), out.end(), 0.0f);
  if (residual_ && !std::isfinite(residual_radius_m_)) {
    auto r = residual_->Evaluate(points);
    if (!r.ok()) return r.status();
    for (std::size_t p = 0; p < points.size(); ++p) out[p] = static_cast<float>((*r)[p]);
  } else if (residual_) {
    // Only the points within the radius of a sensor take a residual: spread it there alone.
    std::vector<float> distance(points.size());
    NearestDistances(live_, points, distance);
    std::vector<std::size_t> near;
    std::vector<Vec3> at;
    for (std::size_t p = 0; p < points.size(); ++p)
      if (distance[p] < residual_radius_m_) {
        near.push_back(p);
        at.push_back(points[p]);
      }
    if (!at.empty()) {
      auto r = residual_->Evaluate(at);
      if (!r.ok()) return r.status();
      for (std::size_t m = 0; m < near.size(); ++m)
        out[near[m]] = static_cast<float>((*r)[m] * Reach(distance[near[m]], residual_radius_m_));
    }
  }
  for (std::size_t p = 0; p < points.size(); ++p)
    out[p] = ToFieldValue(static_cast<double>(out[p]) + Trend(temperature[p], points[p].x));
  return Status::Ok();
}

Status MeasuredField::Evaluate(const GridSpec& grid, std::span<const float> temperature, std::span<float> out) const {
  if (temperature.size() != grid.size() || out.size() != grid.size())
    return Status::InvalidArgument("measured field: sizes differ");
  if (residual_ && !std::isfinite(residual_radius_m_)) {
    TS_RETURN_IF_ERROR(residual_->Evaluate(grid, out));
  } else {
    std::fill(out.begin(), out.end(), 0.0f);
  }
  if (residual_ && std::isfinite(residual_radius_m_)) {
    // Only the points within the radius of a sensor take a residual: spread it there alone.
    thread_local std::vector<float> distance;
    thread_local std::vector<std::size_t> near;
    thread_local std::vector<Vec3> points;
    distance.resize(grid.size());
    NearestDistances(live_, grid, distance);
    near.clear();
    points.clear();
    for (int i = 0; i < grid.nx; ++i)
      for (int j = 0; j < grid.ny; ++j)
        for (int k = 0; k < grid.nz; ++k) {
          const std::size_t idx = grid.Index(i, j, k);
          if (distance[idx] >= residual_radius_m_) continue;
          near.push_back(idx);
          points.push_back(grid.Point(i, j, k));
        }
    if (!points.empty()) {
      auto r = residual_->Evaluate(points);
      if (!r.ok()) return r.status();
      for (std::size_t n = 0; n < near.size(); ++n)
        out[near[n]] = static_cast<float>((*r)[n] * Reach(distance[near[n]], residual_radius_m_));
    }
  }
  for (int i = 0; i < grid.nx; ++i) {
    const double x = grid.Point(i, 0, 0).x;
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) {
        const std::size_t idx = grid.Index(i, j, k);
        out[idx] = ToFieldValue(static_cast<double>(out[idx]) + Trend(temperature[idx], x));
      }
  }
  return Status::Ok();
}

}  // namespace ts::core::internal
