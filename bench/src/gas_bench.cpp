#include "gas_bench.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "table.h"
#include "ts/core/derivation.h"
#include "ts/core/dose.h"
#include "ts/core/field_model.h"
#include "ts/core/gas_calibration.h"
#include "ts/core/idw_interpolation.h"
#include "ts/core/interpolation.h"
#include "ts/core/pile_interpolation.h"
#include "ts/core/queries.h"
#include "ts/core/route_dose.h"
#include "ts/core/temporal.h"

namespace ts::bench {
namespace {

using core::MeasuredQuantity;
using core::Vec3;

enum class Method { kBlend, kCalibrated, kIdwOnly, kTrendOnly, kRebuilt };
constexpr std::array kMethods{Method::kBlend, Method::kCalibrated, Method::kIdwOnly, Method::kTrendOnly};

std::string MethodName(Method m) {
  switch (m) {
    case Method::kBlend: return "blend";
    case Method::kCalibrated: return "calibrated";
    case Method::kIdwOnly: return "idw-only";
    case Method::kTrendOnly: return "trend-only";
    case Method::kRebuilt: return "calibrated-rebuilt";
  }
  return "";
}

std::size_t Index(MeasuredQuantity q) { return static_cast<std::size_t>(q); }

core::Field FieldOf(MeasuredQuantity q) {
  switch (q) {
    case MeasuredQuantity::kO2: return core::Field::kO2;
    case MeasuredQuantity::kCo: return core::Field::kCo;
    case MeasuredQuantity::kCo2: return core::Field::kCo2;
    case MeasuredQuantity::kSmoke: return core::Field::kExtinction;
  }
  return core::Field::kCo;
}

std::optional<MeasuredQuantity> QuantityOfSensor(const core::Sensor& s) {
  switch (s.quantity) {
    case core::Quantity::kO2: return MeasuredQuantity::kO2;
    case core::Quantity::kCo: return MeasuredQuantity::kCo;
    case core::Quantity::kCo2: return MeasuredQuantity::kCo2;
    case core::Quantity::kExtinctionCoefficient:
    case core::Quantity::kOpticalDensity: return MeasuredQuantity::kSmoke;
    default: return std::nullopt;
  }
}

// What FieldModel's output does to a quantity (field_model.cpp, DeriveWith).
double ClampQuantity(MeasuredQuantity q, double v) {
  if (!std::isfinite(v)) return v;
  if (q == MeasuredQuantity::kO2 || q == MeasuredQuantity::kCo2) return std::clamp(v, 0.0, 100.0);
  return std::max(0.0, v);
}

// The models of this study: temperature by pile (the method issue 14's report is stated for, named
// here rather than taken from FieldModelOptions' default), knot cache as given (0: every prediction
// prepares its instant; the answers are the same either way).
core::FieldModelOptions PileOptions(std::size_t knot_cache_bytes) {
  core::FieldModelOptions o;
  o.method = core::InterpolationMethod::kPile;
  o.knot_cache_bytes = knot_cache_bytes;
  return o;
}
std::size_t DefaultKnotCache() { return core::FieldModelOptions{}.knot_cache_bytes; }

double DerivedValue(MeasuredQuantity q, const core::DerivedAir& air) {
  switch (q) {
    case MeasuredQuantity::kO2: return air.o2_pct;
    case MeasuredQuantity::kCo: return air.co_ppm;
    case MeasuredQuantity::kCo2: return air.co2_pct;
    case MeasuredQuantity::kSmoke: return air.extinction_per_m;
  }
  return 0;
}

// The live samples of a quantity at t (smoke as the extinction coefficient), finite only.
std::vector<core::PointSample> LiveSamples(const core::Experiment& e, MeasuredQuantity q, double t) {
  std::vector<core::PointSample> out;
  auto add = [&](core::Quantity quantity, double factor) {
    for (auto s : core::SamplesAt(e.sensors, quantity, t)) {
      if (!std::isfinite(s.value)) continue;
      s.value *= factor;
      out.push_back(s);
    }
  };
  switch (q) {
    case MeasuredQuantity::kO2: add(core::Quantity::kO2, 1); break;
    case MeasuredQuantity::kCo: add(core::Quantity::kCo, 1); break;
    case MeasuredQuantity::kCo2: add(core::Quantity::kCo2, 1); break;
    case MeasuredQuantity::kSmoke:
      add(core::Quantity::kExtinctionCoefficient, 1);
      add(core::Quantity::kOpticalDensity, std::numbers::ln10);
      break;
  }
  return out;
}

// One vector of values per measured quantity (empty for those not asked for).
using Values = std::array<std::vector<double>, core::kMeasuredQuantities>;

// The values of `qs` at `points` at t by method `m`, on `model`'s experiment and temperature method.
Result<Values> Predict(Method m, const core::FieldModel& model, double t, std::span<const Vec3> points,
                       std::span<const MeasuredQuantity> qs) {
  Values out;
  const core::Experiment& e = model.experiment();
  if (m == Method::kCalibrated) {
    std::vector<core::Field> fields;
    for (auto q : qs) fields.push_back(FieldOf(q));
    auto v = model.At(t, fields, points);
    if (!v.ok()) return v.status();
    for (std::size_t i = 0; i < qs.size(); ++i) out[Index(qs[i])] = std::move((*v)[i]);
    return out;
  }
  const core::FieldModelOptions options = PileOptions(0);  // the models' temperature method
  const auto temperature_samples = core::SamplesAt(e.sensors, core::Quantity::kTemperature, t);
  auto temperature = core::InterpolateAt(options.method, temperature_samples, points, options.interpolation);
  if (!temperature.ok()) return temperature.status();
  const core::DerivationParams& params = model.derivation();
  for (auto q : qs) {
    std::vector<double>& v = out[Index(q)];
    v.assign(points.size(), std::numeric_limits<double>::quiet_NaN());
    const auto live = LiveSamples(e, q, t);
    if (live.empty()) continue;  // no analyser of it live now: nothing to spread (NaN, counted)
    if (m == Method::kBlend) {
      auto idw = core::IdwInterpolator::Create(live, core::ClassicShepardOptions());
      if (!idw.ok()) return idw.status();
      auto spread = idw->Evaluate(points);
      if (!spread.ok()) return spread.status();
      const double radius = std::max(e.info.tunnel.height_m, 1e-6);
      for (std::size_t p = 0; p < points.size(); ++p) {
        double d2 = std::numeric_limits<double>::infinity();
        for (const auto& s : live) {
          const double dx = points[p].x - s.position.x, dy = points[p].y - s.position.y,
                       dz = points[p].z - s.position.z;
          d2 = std::min(d2, dx * dx + dy * dy + dz * dz);
        }
        const double w = std::max(0.0, 1.0 - std::sqrt(d2) / radius);
        const double derived = DerivedValue(q, core::DeriveFromTemperature((*temperature)[p], params));
        v[p] = ClampQuantity(q, w * (*spread)[p] + (1 - w) * derived);
      }
      continue;
    }
    if (m == Method::kIdwOnly) {
      auto idw = core::IdwInterpolator::Create(live, core::IdwOptions{});
      if (!idw.ok()) return idw.status();
      auto spread = idw->Evaluate(points);
      if (!spread.ok()) return spread.status();
      for (std::size_t p = 0; p < points.size(); ++p) v[p] = ClampQuantity(q, (*spread)[p]);
      continue;
    }
    // trend-only, and the calibrated method rebuilt from the public pieces (trend + the IDW of the
    // residuals on plain values, faded to nothing at the calibration's residual radius)
    std::vector<Vec3> at;
    for (const auto& s : live) at.push_back(s.position);
    auto t_at = core::InterpolateAt(options.method, temperature_samples, at, options.interpolation);
    if (!t_at.ok()) return t_at.status();
    std::vector<core::TrendSample> trend;
    for (std::size_t i = 0; i < live.size(); ++i)
      trend.push_back({core::CorrelationBasis(q, (*t_at)[i], params), live[i].position.x, live[i].value});
    const auto& prior = model.calibration()[Index(q)].At(t).correlation;
    const auto fit = core::FitCorrelation(q, trend, prior, core::DefaultFitRules(q, e.info.tunnel.length_m));
    std::vector<double> residual(points.size(), 0.0);
    if (m == Method::kRebuilt) {
      std::vector<core::PointSample> r(live);
      for (std::size_t i = 0; i < live.size(); ++i)
        r[i].value = live[i].value - fit.correlation.Value(trend[i].basis, trend[i].x_m);
      core::IdwOptions plain;
      plain.vertical_gradients = false;
      auto idw = core::IdwInterpolator::Create(r, plain);
      if (!idw.ok()) return idw.status();
      auto rv = idw->Evaluate(points);
      if (!rv.ok()) return rv.status();
      residual = std::move(rv).value();
      const double radius = model.calibration()[Index(q)].residual_radius_m;
      for (std::size_t p = 0; p < points.size(); ++p) {
        double d2 = std::numeric_limits<double>::infinity();
        for (const auto& s : live) {
          const double dx = points[p].x - s.position.x, dy = points[p].y - s.position.y, dz = points[p].z - s.position.z;
          d2 = std::min(d2, dx * dx + dy * dy + dz * dz);
        }
        if (std::isfinite(radius)) residual[p] *= std::max(0.0, 1.0 - std::sqrt(d2) / radius);
      }
    }
    for (std::size_t p = 0; p < points.size(); ++p)
      v[p] = ClampQuantity(q, fit.correlation.Value(core::CorrelationBasis(q, (*temperature)[p], params), points[p].x) +
                                  residual[p]);
  }
  return out;
}

struct Stats {
  double n = 0, sum = 0, sum_sq = 0, max_abs = 0;
  void Add(double err) {
    if (!std::isfinite(err)) return;
    n += 1;
    sum += err;
    sum_sq += err * err;
    max_abs = std::max(max_abs, std::abs(err));
  }
  double rms() const { return n > 0 ? std::sqrt(sum_sq / n) : std::nan(""); }
  double mean() const { return n > 0 ? sum / n : std::nan(""); }
};

// ------------------------------------------------------------------ (1) Memorial leave-one-out

constexpr double kMemorialTimes[] = {300, 600, 900, 1200};

struct LooCase {
  std::unique_ptr<core::Experiment> experiment;  // the copy without the analyser (the model borrows it)
  std::unique_ptr<core::FieldModel> model;
  core::Sensor removed;
  bool extrapolated = false, end_station = false;
};

Status RunMemorial(const core::Experiment& memorial, const TimingBudget& budget, Table& loo, Table& timing,
                   Table& meta) {
  std::vector<std::size_t> analysers;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  for (std::size_t i = 0; i < memorial.sensors.size(); ++i)
    if (memorial.sensors[i].quantity == core::Quantity::kCo) {
      analysers.push_back(i);
      x_lo = std::min(x_lo, memorial.sensors[i].position.x);
      x_hi = std::max(x_hi, memorial.sensors[i].position.x);
    }
  const core::FieldModelOptions options = PileOptions(0);
  std::vector<LooCase> cases;
  std::vector<double> create_s;
  for (std::size_t idx : analysers) {
    LooCase c;
    c.removed = memorial.sensors[idx];
    c.experiment = std::make_unique<core::Experiment>(memorial);
    c.experiment->sensors.erase(c.experiment->sensors.begin() + static_cast<std::ptrdiff_t>(idx));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : c.experiment->sensors)
      if (s.quantity == core::Quantity::kCo) {
        lo = std::min(lo, s.position.x);
        hi = std::max(hi, s.position.x);
      }
    c.extrapolated = c.removed.position.x < lo - 1e-6 || c.removed.position.x > hi + 1e-6;
    c.end_station = std::abs(c.removed.position.x - x_lo) < 1e-6 || std::abs(c.removed.position.x - x_hi) < 1e-6;
    const double c0 = ThreadCpuSeconds();
    auto model = core::FieldModel::Create(*c.experiment, options);
    create_s.push_back(ThreadCpuSeconds() - c0);
    if (!model.ok()) return model.status();
    c.model = std::make_unique<core::FieldModel>(std::move(model).value());
    cases.push_back(std::move(c));
  }
  const MeasuredQuantity co[] = {MeasuredQuantity::kCo};
  double rebuilt_diff = 0, cache_diff = 0;
  std::map<std::string, Stats> summary;  // method -> headline errors
  std::size_t extrapolated = 0, headline = 0;
  for (const LooCase& c : cases) {
    const Vec3 p[] = {c.removed.position};
    auto row = [&](double t, const char* set, Method m, double predicted, double measured) {
      loo.Row({c.removed.id, Num(p[0].x), Num(p[0].z), Num(t), set, MethodName(m), Num(predicted), Num(measured),
               Num(predicted - measured), c.extrapolated ? "1" : "0", c.end_station ? "1" : "0"});
    };
    auto run = [&](double t, double measured, const char* set) -> Status {
      for (Method m : kMethods) {
        auto v = Predict(m, *c.model, t, p, co);
        if (!v.ok()) return v.status();
        const double predicted = (*v)[Index(MeasuredQuantity::kCo)][0];
        row(t, set, m, predicted, measured);
        if (set[0] == 'g') summary[MethodName(m)].Add(predicted - measured);
        if (m == Method::kCalibrated) {
          auto r = Predict(Method::kRebuilt, *c.model, t, p, co);
          if (!r.ok()) return r.status();
          rebuilt_diff = std::max(rebuilt_diff, std::abs((*r)[Index(MeasuredQuantity::kCo)][0] - predicted));
        }
      }
      return Status::Ok();
    };
    for (double t : kMemorialTimes) {
      const auto measured = core::SampleAt(c.removed.series, t);
      if (!measured || !std::isfinite(*measured)) continue;
      TS_RETURN_IF_ERROR(run(t, *measured, "grid"));
      ++headline;
      if (c.extrapolated) ++extrapolated;
      if (&c == &cases.front()) {  // the knot cache changes no answer
        auto def = core::FieldModel::Create(*c.experiment, PileOptions(DefaultKnotCache()));
        if (!def.ok()) return def.status();
        const core::Field f[] = {core::Field::kCo};
        auto a = def->At(t, f, p);
        auto b = c.model->At(t, f, p);
        if (!a.ok() || !b.ok()) return Status::Internal("memorial: At failed");
        cache_diff = std::max(cache_diff, std::abs((*a)[0][0] - (*b)[0][0]));
      }
    }
    for (std::size_t i = 0; i < c.removed.series.times_s.size(); ++i) {
      const double measured = c.removed.series.values[i];
      if (!std::isfinite(measured)) continue;
      TS_RETURN_IF_ERROR(run(c.removed.series.times_s[i], measured, "all"));
    }
  }
  // Time per prediction: the headline cases, each method as a whole (temperature included).
  for (Method m : kMethods) {
    std::size_t n = 0;
    Status failed = Status::Ok();
    const Timing tm = TimeIt(
        [&] {
          n = 0;
          for (const LooCase& c : cases) {
            const Vec3 p[] = {c.removed.position};
            for (double t : kMemorialTimes) {
              auto v = Predict(m, *c.model, t, p, co);
              if (!v.ok()) failed = v.status();
              ++n;
            }
          }
        },
        budget);
    TS_RETURN_IF_ERROR(failed);
    timing.Row({"memorial", MethodName(m), "co at the held-out analyser", std::to_string(n),
                Num(tm.median_s / static_cast<double>(n) * 1e6), Num(tm.min_s / static_cast<double>(n) * 1e6),
                std::to_string(tm.repeats)});
  }
  timing.Row({"memorial", "calibrated", "FieldModel::Create (calibration) per held-out case",
              std::to_string(create_s.size()), Num(Median(create_s) * 1e6),
              Num(*std::min_element(create_s.begin(), create_s.end()) * 1e6), "1"});
  meta.Row({"memorial_analysers", std::to_string(analysers.size())});
  meta.Row({"memorial_headline_predictions", std::to_string(headline)});
  meta.Row({"memorial_extrapolated_predictions", std::to_string(extrapolated)});
  meta.Row({"memorial_calibrated_vs_rebuilt_max_abs_ppm", Num(rebuilt_diff)});
  meta.Row({"memorial_knot_cache_vs_none_max_abs_ppm", Num(cache_diff)});
  std::printf("gases (1) Memorial 615B leave-one-CO-analyser-out, %zu analysers, t = 300/600/900/1200 s "
              "(%zu predictions, %zu extrapolated along x):\n",
              analysers.size(), headline, extrapolated);
  for (Method m : kMethods) {
    const Stats& s = summary[MethodName(m)];
    std::printf("  %-11s RMS %8.1f ppm  mean signed %+8.1f ppm  max |e| %8.1f ppm\n", MethodName(m).c_str(), s.rms(),
                s.mean(), s.max_abs);
  }
  std::printf("  calibrated (FieldModel::At) against the same rebuilt from public pieces: max |diff| %.3g ppm\n",
              rebuilt_diff);
  return Status::Ok();
}

// ------------------------------------------------------------------ (2) FDS thinned lattice

constexpr double kFdsTimes[] = {30, 60, 120};
constexpr double kStationX[] = {1.9, 3.9, 5.9, 7.9, 9.9};
constexpr double kStationZ[] = {0.045, 0.165, 0.285};
constexpr MeasuredQuantity kAllQ[] = {MeasuredQuantity::kO2, MeasuredQuantity::kCo, MeasuredQuantity::kCo2,
                                      MeasuredQuantity::kSmoke};

bool Near(double a, double b) { return std::abs(a - b) < 1e-3; }

bool IsAnalyserPosition(const Vec3& p) {
  if (std::abs(p.y) > 1e-3) return false;
  const bool x = std::any_of(std::begin(kStationX), std::end(kStationX), [&](double v) { return Near(v, p.x); });
  const bool z = std::any_of(std::begin(kStationZ), std::end(kStationZ), [&](double v) { return Near(v, p.z); });
  return x && z;
}

struct FdsTruth {
  std::array<std::vector<const core::Sensor*>, core::kMeasuredQuantities> points;  // lattice minus analysers
  std::vector<core::Sensor> analysers;
};

FdsTruth SplitLattice(const FdsData& fds) {
  FdsTruth out;
  for (const auto& s : fds.truth) {
    const auto q = QuantityOfSensor(s);
    if (!q) continue;
    if (IsAnalyserPosition(s.position))
      out.analysers.push_back(s);
    else
      out.points[Index(*q)].push_back(&s);
  }
  return out;
}

Status ScoreLattice(const core::FieldModel& model, const FdsTruth& truth, Table& table,
                    std::map<std::string, std::array<Stats, 4>>& at_120) {
  for (double t : kFdsTimes) {
    for (Method m : kMethods) {
      for (MeasuredQuantity q : kAllQ) {
        const auto& sensors = truth.points[Index(q)];
        std::vector<Vec3> points;
        for (const auto* s : sensors) points.push_back(s->position);
        const MeasuredQuantity one[] = {q};
        auto v = Predict(m, model, t, points, one);
        if (!v.ok()) return v.status();
        Stats s;
        double truth_sum = 0, truth_max = 0;
        for (std::size_t i = 0; i < sensors.size(); ++i) {
          const double want = core::SampleAt(sensors[i]->series, t).value_or(std::nan(""));
          if (!std::isfinite(want)) continue;
          s.Add((*v)[Index(q)][i] - want);
          truth_sum += want;
          truth_max = std::max(truth_max, want);
        }
        table.Row({Num(t), MethodName(m), std::string(core::MeasuredQuantityName(q)),
                   std::string(core::MeasuredQuantityUnit(q)), Num(s.n), Num(s.rms()), Num(s.mean()),
                   Num(s.max_abs), Num(s.n > 0 ? truth_sum / s.n : std::nan("")), Num(truth_max)});
        if (t == 120) at_120[MethodName(m)][Index(q)] = s;
      }
    }
  }
  return Status::Ok();
}

Status RunFdsLattice(const FdsData& fds, const FdsTruth& truth, const core::FieldModel& model,
                     const TimingBudget& budget, Table& lattice, Table& loso, Table& timing) {
  std::map<std::string, std::array<Stats, 4>> at_120;
  TS_RETURN_IF_ERROR(ScoreLattice(model, truth, lattice, at_120));
  // Time per prediction: all four quantities on the truth lattice at t = 60 s.
  std::vector<Vec3> every;
  for (const auto* s : truth.points[Index(MeasuredQuantity::kCo)]) every.push_back(s->position);
  for (Method m : kMethods) {
    Status failed = Status::Ok();
    const Timing tm = TimeIt(
        [&] {
          auto v = Predict(m, model, 60, every, kAllQ);
          if (!v.ok()) failed = v.status();
        },
        budget);
    TS_RETURN_IF_ERROR(failed);
    const double n = 4.0 * static_cast<double>(every.size());
    timing.Row({"fds", MethodName(m), "o2+co+co2+extinction on the truth lattice at t = 60 s",
                std::to_string(static_cast<std::size_t>(n)), Num(tm.median_s / n * 1e6), Num(tm.min_s / n * 1e6),
                std::to_string(tm.repeats)});
  }
  std::printf("gases (2) FDS model tunnel, %zu analysers (o2, co, co2, K at x = 1.9..9.9 every 2 m, y = 0, "
              "z = 0.045/0.165/0.285 m), truth: the other %zu lattice points per quantity; t = 120 s:\n",
              truth.analysers.size(), truth.points[Index(MeasuredQuantity::kCo)].size());
  for (Method m : kMethods) {
    const auto& s = at_120[MethodName(m)];
    std::printf("  %-11s RMS (mean signed): O2 %.3g (%+.3g) %%, CO %.4g (%+.4g) ppm, CO2 %.3g (%+.3g) %%, "
                "K %.3g (%+.3g) 1/m\n",
                MethodName(m).c_str(), s[0].rms(), s[0].mean(), s[1].rms(), s[1].mean(), s[2].rms(), s[2].mean(),
                s[3].rms(), s[3].mean());
  }
  // Leave one station out: its three analysers of each quantity predicted from the other stations.
  const core::FieldModelOptions options = PileOptions(0);
  std::map<std::string, std::array<Stats, 4>> loso_120;
  for (double sx : kStationX) {
    core::Experiment e = fds.experiment;
    std::vector<const core::Sensor*> held;
    for (const auto& s : truth.analysers) {
      if (Near(s.position.x, sx))
        held.push_back(&s);
      else
        e.sensors.push_back(s);
    }
    auto m2 = core::FieldModel::Create(e, options);
    if (!m2.ok()) return m2.status();
    const bool end = sx == kStationX[0] || sx == kStationX[std::size(kStationX) - 1];
    for (double t : kFdsTimes)
      for (Method m : kMethods)
        for (const auto* s : held) {
          const auto q = *QuantityOfSensor(*s);
          const Vec3 p[] = {s->position};
          const MeasuredQuantity one[] = {q};
          auto v = Predict(m, *m2, t, p, one);
          if (!v.ok()) return v.status();
          const double want = core::SampleAt(s->series, t).value_or(std::nan(""));
          const double got = (*v)[Index(q)][0];
          loso.Row({Num(sx), Num(s->position.z), Num(t), MethodName(m), std::string(core::MeasuredQuantityName(q)),
                    Num(got), Num(want), Num(got - want), end ? "1" : "0"});
          if (t == 120) loso_120[MethodName(m)][Index(q)].Add(got - want);
        }
  }
  std::printf("  leave-one-station-out (5 stations x 3 heights), t = 120 s, RMS (mean signed):\n");
  for (Method m : kMethods) {
    const auto& s = loso_120[MethodName(m)];
    std::printf("  %-11s O2 %.3g (%+.3g) %%, CO %.4g (%+.4g) ppm, CO2 %.3g (%+.3g) %%, K %.3g (%+.3g) 1/m\n",
                MethodName(m).c_str(), s[0].rms(), s[0].mean(), s[1].rms(), s[1].mean(), s[2].rms(), s[2].mean(),
                s[3].rms(), s[3].mean());
  }
  return Status::Ok();
}

// ------------------------------------------------------------------ (3) FED along routes

// FDS's own FED devices (column id -> value at each time), read from the devc CSV (two header rows).
std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> ReadFedDevices(
    const std::filesystem::path& devc) {
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> out;
  std::ifstream in(devc);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) {
      c.erase(std::remove(c.begin(), c.end(), '"'), c.end());
      c.erase(0, c.find_first_not_of(' '));
      while (!c.empty() && (c.back() == ' ' || c.back() == '\r')) c.pop_back();
      cells.push_back(c);
    }
    return cells;
  };
  if (!std::getline(in, line) || !std::getline(in, line)) return out;
  const auto ids = split(line);
  std::vector<std::size_t> cols;
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i].starts_with("FED_")) cols.push_back(i);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.size() != ids.size()) continue;
    const double t = std::strtod(cells[0].c_str(), nullptr);
    for (std::size_t c : cols) {
      out[ids[c]].first.push_back(t);
      out[ids[c]].second.push_back(std::strtod(cells[c].c_str(), nullptr));
    }
  }
  return out;
}

// The blend's FED along the walk of `q`, without a FieldModel (only for its derivation constants):
// the same walk plan and integration as QueryRouteDose.
Result<double> BlendFed(const core::FieldModel& model, const core::DoseQuery& q) {
  const auto& info = model.experiment().info;
  const double step_m = std::min(info.tunnel.width_m, info.tunnel.height_m) / 16.0;
  auto walk = core::PlanWalk({q.route, q.speed_m_s, q.start_time_s, q.max_step_s, step_m, q.max_steps});
  if (!walk.ok()) return walk.status();
  std::vector<core::Conditions> conditions;
  const core::FieldModelOptions options = PileOptions(0);
  for (const auto& p : *walk) {
    const Vec3 at[] = {p.position};
    auto v = Predict(Method::kBlend, model, p.time_s, at, kAllQ);
    if (!v.ok()) return v.status();
    auto temperature = core::InterpolateAt(
        options.method, core::SamplesAt(model.experiment().sensors, core::Quantity::kTemperature, p.time_s), at,
        options.interpolation);
    if (!temperature.ok()) return temperature.status();
    const double k = (*v)[Index(MeasuredQuantity::kSmoke)][0];
    conditions.push_back({(*temperature)[0], (*v)[Index(MeasuredQuantity::kO2)][0],
                          (*v)[Index(MeasuredQuantity::kCo)][0], (*v)[Index(MeasuredQuantity::kCo2)][0],
                          k / std::numbers::ln10,
                          core::LocalVisibility(k, info.thresholds.visibility_factor, info.thresholds.max_visibility_m)});
  }
  return core::IntegrateDose(*walk, conditions, q.dose, q.rule, core::ScalingOf(info).time).total.fed();
}

struct Route {
  std::string name;
  core::DoseQuery query;
  std::string fds_device;  // FDS's FED device at the standing point, when one is there
};

Status RunDose(const FdsData& fds, const FdsTruth& truth, const std::filesystem::path& devc,
               const TimingBudget& budget, Table& dose, Table& meta) {
  // The model scale the README implies (head height 1.6 m full scale at 0.096 m): N = 16.7; walking at
  // 1 m/s full scale is 1 / sqrt(N) m/s in the model (Froude).
  const double n_scale = 1.6 / 0.096;
  const double speed = 1.0 / std::sqrt(n_scale);
  meta.Row({"fds_scale_as_imported", fds.experiment.info.scale + " " + Num(fds.experiment.info.scale_factor)});
  meta.Row({"fds_scale_factor_assumed", Num(n_scale)});
  meta.Row({"fds_walk_speed_m_s", Num(speed)});
  std::vector<Route> routes;
  for (double x : {3.5, 5.5, 9.5}) {
    Route r;
    r.name = fmt::format("stand x={:.1f} 0-120 s", x);
    r.query.route = {{{x, 0, 0.105}, 0.0}, {{x, 0, 0.105}, 120.0}};
    r.fds_device = fmt::format("FED_x{:.4f}_y0.2000_z0.1050", x);
    routes.push_back(r);
  }
  {
    Route r;
    r.name = "walk x=9.9->2.0 from 60 s";
    r.query.route = {{{9.9, 0, 0.105}, {}}, {{2.0, 0, 0.105}, {}}};
    r.query.speed_m_s = speed;
    r.query.start_time_s = 60;
    routes.push_back(r);
  }
  for (auto& r : routes) r.query.dose.mode = core::DoseMode::kFds;
  const auto devices = ReadFedDevices(devc);

  std::printf("gases (3) FED (FDS mode) on the FDS tunnel, reference: every lattice point as a sensor:\n");
  for (bool model_scale : {false, true}) {
    core::Experiment thin = fds.experiment, full = fds.experiment;
    thin.sensors.insert(thin.sensors.end(), truth.analysers.begin(), truth.analysers.end());
    full.sensors.insert(full.sensors.end(), fds.truth.begin(), fds.truth.end());
    if (model_scale) {
      for (auto* e : {&thin, &full}) {
        e->info.scale = "model";
        e->info.scale_factor = n_scale;
      }
    }
    auto thin_model = core::FieldModel::Create(thin, PileOptions(DefaultKnotCache()));
    auto full_model = core::FieldModel::Create(full, PileOptions(DefaultKnotCache()));
    if (!thin_model.ok()) return thin_model.status();
    if (!full_model.ok()) return full_model.status();
    const std::string scale = model_scale ? "model 1:" + Num(std::round(n_scale * 10) / 10) : "as imported (full)";
    for (const Route& r : routes) {
      Result<core::DoseAnswer> ref = Status::Internal("unset"), cal = Status::Internal("unset");
      Result<double> blend = Status::Internal("unset");
      // The reference (3,808 sensors) once: about a second a query, and not a method on trial.
      const double c0 = ThreadCpuSeconds();
      ref = core::QueryRouteDose(*full_model, r.query);
      const double ref_s = ThreadCpuSeconds() - c0;
      const Timing t_ref{ref_s, ref_s, std::nan(""), 1};
      const Timing t_cal = TimeIt([&] { cal = core::QueryRouteDose(*thin_model, r.query); }, budget);
      core::DoseQuery banded = r.query;
      banded.band = true;
      auto band = core::QueryRouteDose(*thin_model, banded);
      if (!band.ok()) return band.status();
      const Timing t_blend = TimeIt([&] { blend = BlendFed(*thin_model, r.query); }, budget);
      if (!ref.ok()) return ref.status();
      if (!cal.ok()) return cal.status();
      if (!blend.ok()) return blend.status();
      double fds_fed = std::nan("");
      if (auto it = devices.find(r.fds_device); !model_scale && it != devices.end()) {
        core::Series s;
        s.times_s = it->second.first;
        for (double v : it->second.second) s.values.push_back(static_cast<float>(v));
        fds_fed = core::SampleAt(s, 120).value_or(std::nan("")) - core::SampleAt(s, 0).value_or(0);
      }
      const double ref_fed = ref->dose.total.fed();
      auto add = [&](const std::string& method, double fed, const Timing& tm, std::size_t steps) {
        dose.Row({r.name, scale, method, Num(fed), Num(ref_fed > 0 ? (fed - ref_fed) / ref_fed : std::nan("")),
                  Num(fds_fed), std::to_string(steps), Num(tm.median_s * 1e3), std::to_string(tm.repeats),
                  ref->full_scale_time ? "1" : "0"});
      };
      add("reference", ref_fed, t_ref, ref->dose.steps.size());
      add("calibrated", cal->dose.total.fed(), t_cal, cal->dose.steps.size());
      const Timing untimed{std::nan(""), std::nan(""), std::nan(""), 0};
      add("calibrated-band-low", band->band->low.fed(), untimed, band->dose.steps.size());
      add("calibrated-band-high", band->band->high.fed(), untimed, band->dose.steps.size());
      add("blend", *blend, t_blend, cal->dose.steps.size());
      const std::string device = std::isfinite(fds_fed) ? fmt::format(", FDS's FED device {:.4g}", fds_fed) : "";
      std::printf("  %-26s %-20s reference FED %.4g, calibrated %.4g (%+.1f %%; band %.4g to %.4g), blend %.4g (%+.1f %%)%s\n",
                  r.name.c_str(), scale.c_str(), ref_fed, cal->dose.total.fed(),
                  100 * (cal->dose.total.fed() - ref_fed) / ref_fed, band->band->low.fed(), band->band->high.fed(),
                  *blend, 100 * (*blend - ref_fed) / ref_fed, device.c_str());
    }
  }
  return Status::Ok();
}

}  // namespace

Status RunGases(const core::Experiment& memorial, const FdsData& fds, const std::filesystem::path& fds_devc,
                const std::filesystem::path& out, const TimingBudget& budget) {
  Table meta(out / "gas_meta.csv", {"key", "value"});
  Table loo(out / "gas_memorial_loo.csv", {"sensor", "x_m", "z_m", "time_s", "set", "method", "predicted_ppm",
                                           "measured_ppm", "error_ppm", "extrapolated", "end_station"});
  Table timing(out / "gas_timing.csv",
               {"dataset", "method", "what", "predictions", "us_per_prediction_median", "us_per_prediction_min",
                "repeats"});
  Table lattice(out / "gas_fds.csv", {"time_s", "method", "quantity", "unit", "n", "rms", "mean_signed", "max_abs",
                                      "truth_mean", "truth_max"});
  Table loso(out / "gas_fds_loso.csv",
             {"station_x_m", "z_m", "time_s", "method", "quantity", "predicted", "truth", "error", "end_station"});
  Table dose(out / "gas_dose.csv", {"route", "scale", "method", "fed", "fed_rel_error", "fds_device_fed", "steps",
                                    "ms_median", "repeats", "full_scale_time"});
  TS_RETURN_IF_ERROR(RunMemorial(memorial, budget, loo, timing, meta));
  if (!fds.full_lattice) {
    meta.Row({"fds", "trimmed copy: no lattice to thin, FDS parts skipped"});
    std::printf("gases (2), (3): skipped (the trimmed FDS copy has no lattice; give --fds-full)\n");
  } else {
    const FdsTruth truth = SplitLattice(fds);
    core::Experiment thin = fds.experiment;
    thin.sensors.insert(thin.sensors.end(), truth.analysers.begin(), truth.analysers.end());
    auto model = core::FieldModel::Create(thin, PileOptions(0));
    if (!model.ok()) return model.status();
    meta.Row({"fds_analysers", std::to_string(truth.analysers.size())});
    meta.Row({"fds_analyser_layout", "x 1.9/3.9/5.9/7.9/9.9 m; y 0 (centreline); z 0.045/0.165/0.285 m; o2 co co2 K"});
    meta.Row({"fds_truth_points_per_quantity", std::to_string(truth.points[Index(MeasuredQuantity::kCo)].size())});
    TS_RETURN_IF_ERROR(RunFdsLattice(fds, truth, *model, budget, lattice, loso, timing));
    TS_RETURN_IF_ERROR(RunDose(fds, truth, fds_devc, budget, dose, meta));
  }
  for (const Table* t : {&meta, &loo, &timing, &lattice, &loso, &dose})
    if (!t->ok()) return Status::IoError(out.string() + ": a gas table could not be written");
  return Status::Ok();
}

}  // namespace ts::bench
