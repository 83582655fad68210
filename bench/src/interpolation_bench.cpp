#include "interpolation_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <span>
#include <string>

#include "scenarios.h"
#include "ts/core/field_model.h"
#include "ts/core/temporal.h"

namespace ts::bench {
namespace {

struct Score {
  std::size_t n = 0, seen = 0, worst = 0;  // worst: the index (among all Add calls) of the largest error
  double sum_sq = 0, max_abs = 0, worst_truth = NAN;
  void Add(double predicted, double truth) {
    const std::size_t index = seen++;
    if (!std::isfinite(truth)) return;
    // A non-finite prediction would be a core bug; it counts as an infinite error, never as skipped.
    const double e = std::isfinite(predicted) ? std::abs(predicted - truth) : INFINITY;
    ++n;
    sum_sq += e * e;
    if (e > max_abs || n == 1) {
      max_abs = e;
      worst = index;
      worst_truth = truth;
    }
  }
  double rms() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : NAN; }
  // "(x y z) truth T" of the worst point, given the points scored in order.
  std::string WorstAt(std::span<const core::Vec3> where) const {
    if (!n || worst >= where.size()) return "";
    const core::Vec3& p = where[worst];
    return fmt::format("({:.2f} {:.2f} {:.3f}) truth {:.1f}", p.x, p.y, p.z, worst_truth);
  }
};

std::vector<core::Vec3> GridPoints(const core::GridSpec& g) {
  std::vector<core::Vec3> p;
  p.reserve(g.size());
  for (int i = 0; i < g.nx; ++i)
    for (int j = 0; j < g.ny; ++j)
      for (int k = 0; k < g.nz; ++k) p.push_back(g.Point(i, j, k));
  return p;
}

Result<core::FieldModel> ModelFor(const core::Experiment& e, const Variant& v) {
  core::FieldModelOptions o;
  o.method = v.method;
  o.interpolation = v.options;
  return core::FieldModel::Create(e, o);
}

struct FrameTimes {
  Timing temperature, six;
};

// Times one frame of temperature and one of the six fields on `grid`; `temperature` gets the
// values of the first (for scoring).
Result<FrameTimes> TimeFrames(const core::FieldModel& model, double t, const core::GridSpec& grid,
                              const TimingBudget& budget, std::vector<float>* temperature) {
  const core::Field temp[] = {core::Field::kTemperature};
  Status failed;
  auto once = [&](std::span<const core::Field> fields, bool keep) {
    auto frame = model.OnGrid(t, fields, grid);
    if (!frame.ok()) {
      failed = frame.status();
      return;
    }
    if (keep && temperature) *temperature = std::move(frame->fields[0].values);
  };
  FrameTimes out;
  out.temperature = TimeIt([&] { once(temp, true); }, budget);
  out.six = TimeIt([&] { once(kSixFields, false); }, budget);
  if (!failed.ok()) return failed;
  return out;
}

std::string Ms(double s) { return Num(s * 1e3); }

void FrameRow(const InterpolationBench& b, const std::string& dataset, const std::string& case_name,
              const std::string& method, const std::string& grid_label, std::size_t cells, int fields,
              std::size_t sensors, const Timing& t, const Score& s, std::span<const core::Vec3> where = {}) {
  b.tables.frames->Row({dataset, case_name, method, grid_label, std::to_string(cells), std::to_string(fields),
                        std::to_string(sensors), Ms(t.median_s), Ms(t.min_s), Ms(t.wall_median_s),
                        std::to_string(t.repeats), Num(s.rms()), s.n ? Num(s.max_abs) : "nan", std::to_string(s.n),
                        s.WorstAt(where)});
}

std::optional<core::Field> FieldOf(core::Quantity q) {
  switch (q) {
    case core::Quantity::kTemperature: return core::Field::kTemperature;
    case core::Quantity::kO2: return core::Field::kO2;
    case core::Quantity::kCo: return core::Field::kCo;
    case core::Quantity::kCo2: return core::Field::kCo2;
    case core::Quantity::kExtinctionCoefficient: return core::Field::kExtinction;
    default: return std::nullopt;
  }
}

// What a first frame pays on top of the timed ones: the triangulation of the live sensors.
void TimeTriangulation(const InterpolationBench& b, const std::string& dataset,
                       const std::vector<core::PointSample>& samples) {
  Result<core::DelaunayInterpolator> d = Status::Internal("unset");
  const Timing t = TimeIt([&] { d = core::DelaunayInterpolator::Create(samples); }, b.budget);
  b.tables.triangulation->Row({dataset, std::to_string(samples.size()), d.ok() ? std::to_string(d->dimension()) : "-",
                               Ms(t.median_s), Ms(t.min_s), std::to_string(t.repeats)});
}

}  // namespace

std::vector<Variant> InterpolationVariants() {
  std::vector<Variant> v;
  // The four methods with the defaults the server uses.
  v.push_back({"pile", core::InterpolationMethod::kPile, {}});
  v.push_back({"idw", core::InterpolationMethod::kIdw, {}});
  v.push_back({"rbf", core::InterpolationMethod::kRbf, {}});
  v.push_back({"delaunay", core::InterpolationMethod::kDelaunay, {}});
  // The default: pile with the flame trend (FieldModel fills its scene from the experiment).
  v.push_back({"trend", core::InterpolationMethod::kTrend, {}});
  // For comparison: the previous defaults of idw (Shepard's classic global method) and rbf (r^3,
  // Euclidean), and delaunay with the nearest sensor's value outside the hull.
  core::InterpolationOptions classic;
  classic.idw = core::ClassicShepardOptions();
  v.push_back({"idw-classic", core::InterpolationMethod::kIdw, classic});
  core::InterpolationOptions cubic;
  cubic.rbf.kernel = core::RbfKernel::kCubic;
  cubic.rbf.x_scale = 1;
  cubic.rbf.y_scale = 1;
  v.push_back({"rbf-cubic", core::InterpolationMethod::kRbf, cubic});
  core::InterpolationOptions nearest;
  nearest.delaunay.outside = core::DelaunayOutside::kNearestSensor;
  v.push_back({"delaunay-nearest", core::InterpolationMethod::kDelaunay, nearest});
  // The trend over rbf instead of pile.
  core::InterpolationOptions trend_rbf;
  trend_rbf.trend_background = core::InterpolationMethod::kRbf;
  v.push_back({"trend-rbf", core::InterpolationMethod::kTrend, trend_rbf});
  return v;
}

Status RunAnalytic(const InterpolationBench& b) {
  const core::SyntheticFire fire = MemorialLikeFire();
  constexpr double kT = 300;
  const core::Experiment e = SyntheticExperiment(fire, kT, 1.5, 615);
  const auto samples = core::SamplesAt(e.sensors, core::Quantity::kTemperature, kT);
  TimeTriangulation(b, "analytic", samples);
  for (const GridSize& size : GridSizes()) {
    const core::GridSpec grid = TunnelGrid(e.info.tunnel, size);
    const auto points = GridPoints(grid);
    std::vector<double> truth(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) truth[i] = fire.TemperatureC(points[i], kT);
    TS_RETURN_IF_ERROR(b.dump->Add({"analytic", "t300", size.label, kT, true}, samples, points, truth));
    for (const Variant& v : InterpolationVariants()) {
      auto model = ModelFor(e, v);
      if (!model.ok()) return model.status();
      std::vector<float> values;
      auto times = TimeFrames(*model, kT, grid, b.budget, &values);
      if (!times.ok()) return times.status();
      Score s;
      for (std::size_t i = 0; i < truth.size(); ++i) s.Add(values[i], truth[i]);
      FrameRow(b, "analytic", "t300", v.name, size.label, grid.size(), 1, samples.size(), times->temperature, s,
               points);
      FrameRow(b, "analytic", "t300", v.name, size.label, grid.size(), 6, samples.size(), times->six, {});
    }
  }
  return Status::Ok();
}

Status RunFds(const InterpolationBench& b, const FdsData& fds) {
  const core::Experiment& e = fds.experiment;
  const std::string dataset = "fds";
  constexpr double kTimingT = 60;
  const auto timing_samples = core::SamplesAt(e.sensors, core::Quantity::kTemperature, kTimingT);
  TimeTriangulation(b, dataset, timing_samples);
  for (const GridSize& size : GridSizes()) {
    const core::GridSpec grid = TunnelGrid(e.info.tunnel, size);
    TS_RETURN_IF_ERROR(
        b.dump->Add({dataset, "timing", size.label, kTimingT, false}, timing_samples, GridPoints(grid), {}));
    for (const Variant& v : InterpolationVariants()) {
      auto model = ModelFor(e, v);
      if (!model.ok()) return model.status();
      auto times = TimeFrames(*model, kTimingT, grid, b.budget, nullptr);
      if (!times.ok()) return times.status();
      FrameRow(b, dataset, "timing", v.name, size.label, grid.size(), 1, timing_samples.size(), times->temperature, {});
      FrameRow(b, dataset, "timing", v.name, size.label, grid.size(), 6, timing_samples.size(), times->six, {});
    }
  }
  for (double t : {30.0, 60.0, 120.0}) {
    const auto samples = core::SamplesAt(e.sensors, core::Quantity::kTemperature, t);
    // The truth points of each field at t.
    std::map<core::Field, std::pair<std::vector<core::Vec3>, std::vector<double>>> truth;
    for (const core::Sensor& s : fds.truth) {
      const auto f = FieldOf(s.quantity);
      const auto v = core::SampleAt(s.series, t);
      if (!f || !v) continue;
      truth[*f].first.push_back(s.position);
      truth[*f].second.push_back(*v);
    }
    const std::string case_name = "t" + std::to_string(static_cast<int>(t));
    const std::string lattice_label = "lattice" + std::to_string(truth[core::Field::kTemperature].first.size());
    if (!truth[core::Field::kTemperature].first.empty())
      TS_RETURN_IF_ERROR(b.dump->Add({dataset, case_name, lattice_label, t, true}, samples,
                                     truth[core::Field::kTemperature].first, truth[core::Field::kTemperature].second));
    for (const Variant& v : InterpolationVariants()) {
      auto model = ModelFor(e, v);
      if (!model.ok()) return model.status();
      for (const auto& [field, pts] : truth) {
        const core::Field one[] = {field};
        Result<core::PointValues> predicted = Status::Internal("unset");
        const Timing timing = TimeIt([&] { predicted = model->At(t, one, pts.first); }, b.budget);
        if (!predicted.ok()) return predicted.status();
        Score s;
        double mean = 0;
        for (std::size_t i = 0; i < pts.second.size(); ++i) {
          s.Add((*predicted)[0][i], pts.second[i]);
          mean += pts.second[i] / static_cast<double>(pts.second.size());
        }
        if (field == core::Field::kTemperature)
          FrameRow(b, dataset, case_name, v.name, lattice_label, pts.first.size(), 1, samples.size(), timing, s,
                   pts.first);
        else
          b.tables.derived->Row({dataset, Num(t), v.name, std::string(core::FieldName(field)), std::to_string(s.n),
                                 Num(s.rms()), Num(s.max_abs), Num(mean)});
      }
    }
  }
  return Status::Ok();
}

Status RunLeaveOnePileOut(const InterpolationBench& b, const core::Experiment& memorial) {
  struct Case {
    double pile_x, t;
    std::vector<core::PointSample> train;
    std::vector<core::Vec3> where;
    std::vector<double> truth;
  };
  std::vector<Case> cases;
  const auto piles = TemperaturePiles(memorial, 0.5);
  for (double t : {300.0, 600.0, 900.0, 1200.0}) {
    for (const auto& pile : piles) {
      Case c{memorial.sensors[pile.front()].position.x, t, {}, {}, {}};
      for (std::size_t i = 0; i < memorial.sensors.size(); ++i) {
        const core::Sensor& s = memorial.sensors[i];
        if (s.quantity != core::Quantity::kTemperature) continue;
        const auto v = core::SampleAt(s.series, t);
        if (!v) continue;
        if (std::find(pile.begin(), pile.end(), i) != pile.end()) {
          c.where.push_back(s.position);
          c.truth.push_back(*v);
        } else {
          c.train.push_back({s.position, *v});
        }
      }
      if (c.where.empty() || c.train.empty()) continue;
      const std::string name = "x" + Num(c.pile_x) + "-t" + std::to_string(static_cast<int>(t));
      TS_RETURN_IF_ERROR(b.dump->Add({"lopo", name, "pile", t, true}, c.train, c.where, c.truth));
      cases.push_back(std::move(c));
    }
  }
  // InterpolateAt gets no experiment: the trend's scene is Memorial's, as FieldModel::Create fills it.
  auto derivation = core::DerivationParams::FromTable(memorial.info.derivation);
  if (!derivation.ok()) return derivation.status();
  const core::TunnelScene scene =
      core::SceneOf(memorial.info, derivation->ambient_temperature_c, derivation->heat_of_combustion_kj_kg);
  for (Variant v : InterpolationVariants()) {
    v.options.trend.scene = scene;
    for (const Case& c : cases) {
      auto predicted = core::InterpolateAt(v.method, c.train, c.where, v.options);
      if (!predicted.ok()) return predicted.status();
      Score s;
      for (std::size_t i = 0; i < c.truth.size(); ++i) s.Add((*predicted)[i], c.truth[i]);
      b.tables.lopo->Row({Num(c.pile_x), Num(c.t), v.name, std::to_string(s.n), Num(s.sum_sq), Num(s.max_abs)});
    }
    // The whole sweep, every case once: what a leave-one-out study costs with this method.
    double sink = 0;
    const Timing t = TimeIt([&] {
      for (const Case& c : cases) {
        auto predicted = core::InterpolateAt(v.method, c.train, c.where, v.options);
        if (predicted.ok()) sink += (*predicted)[0];
      }
    }, b.budget);
    if (std::isnan(sink)) return Status::Internal("leave-one-pile-out: NaN reached the checksum");
    b.tables.lopo_time->Row({v.name, std::to_string(cases.size()), Ms(t.median_s), Ms(t.min_s), Ms(t.wall_median_s),
                             std::to_string(t.repeats)});
  }
  return Status::Ok();
}

Status RunMemorialFrames(const InterpolationBench& b, const core::Experiment& memorial) {
  constexpr double kT = 1200;
  const auto samples = core::SamplesAt(memorial.sensors, core::Quantity::kTemperature, kT);
  TimeTriangulation(b, "memorial", samples);
  const GridSize size = GridSizes()[1];
  const core::GridSpec grid = TunnelGrid(memorial.info.tunnel, size);
  for (const Variant& v : InterpolationVariants()) {
    auto model = ModelFor(memorial, v);
    if (!model.ok()) return model.status();
    auto times = TimeFrames(*model, kT, grid, b.budget, nullptr);
    if (!times.ok()) return times.status();
    FrameRow(b, "memorial", "t1200", v.name, size.label, grid.size(), 1, samples.size(), times->temperature, {});
    FrameRow(b, "memorial", "t1200", v.name, size.label, grid.size(), 6, samples.size(), times->six, {});
  }
  return Status::Ok();
}

}  // namespace ts::bench
