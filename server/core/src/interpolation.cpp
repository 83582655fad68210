#include "ts/core/interpolation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "interpolation_input.h"
#include "nearest_sensor.h"

namespace ts::core {
namespace {

Status CheckPileOptions(const InterpolationOptions& options) {
  // A zero tolerance would leave every pile empty.
  if (!(options.pile_x_tolerance_m > 0 && std::isfinite(options.pile_x_tolerance_m)))
    return Status::InvalidArgument("pile_x_tolerance_m must be > 0");
  return Status::Ok();
}

// The pile method does not use y (pile_interpolation.h), so one x-z section is computed and
// copied across the grid's width: nx * nz evaluations instead of nx * ny * nz.
void PileOntoGrid(const PileInterpolator& pile, const GridSpec& grid, std::span<float> out) {
  if (out.empty()) return;
  for (int i = 0; i < grid.nx; ++i) {
    float* first_row = &out[grid.Index(i, 0, 0)];
    for (int k = 0; k < grid.nz; ++k) first_row[k] = internal::ToFieldValue(*pile.At(grid.Point(i, 0, k)));
    for (int j = 1; j < grid.ny; ++j) std::copy_n(first_row, grid.nz, &out[grid.Index(i, j, 0)]);
  }
}

Result<DelaunayInterpolator> MakeDelaunay(std::span<const PointSample> live, const InterpolationOptions& options,
                                          InterpolationCache* cache) {
  return cache ? cache->Delaunay(live, options.delaunay) : DelaunayInterpolator::Create(live, options.delaunay);
}

Status CheckTrend(const InterpolationOptions& options) {
  if (options.trend_background == InterpolationMethod::kTrend)
    return Status::InvalidArgument("trend_background must be a plain method, not trend");
  return CheckTrendOptions(options.trend);
}

Status ValuesOntoGrid(InterpolationMethod method, std::span<const PointSample> live, const GridSpec& grid,
                      const InterpolationOptions& options, std::span<float> out, InterpolationCache* cache) {
  switch (method) {
    case InterpolationMethod::kTrend: {
      TS_RETURN_IF_ERROR(CheckTrend(options));
      TS_RETURN_IF_ERROR(ValuesOntoGrid(options.trend_background, live, grid, options, out, cache));
      FlameTrend::Fit(live, options.trend).Apply(grid, out);
      return Status::Ok();
    }
    case InterpolationMethod::kPile:
      TS_RETURN_IF_ERROR(CheckPileOptions(options));
      PileOntoGrid(PileInterpolator(live, options.pile_x_tolerance_m), grid, out);
      return Status::Ok();
    case InterpolationMethod::kIdw: {
      auto idw = IdwInterpolator::Create(live, options.idw);
      if (!idw.ok()) return idw.status();
      return idw->Evaluate(grid, out);
    }
    case InterpolationMethod::kRbf: {
      auto rbf = RbfInterpolator::Create(live, options.rbf);
      if (!rbf.ok()) return rbf.status();
      return rbf->Evaluate(grid, out);
    }
    case InterpolationMethod::kDelaunay: {
      auto delaunay = MakeDelaunay(live, options, cache);
      if (!delaunay.ok()) return delaunay.status();
      return delaunay->Evaluate(grid, out);
    }
  }
  return Status::InvalidArgument("unknown interpolation method");
}

Result<std::vector<double>> ValuesAt(InterpolationMethod method, std::span<const PointSample> live,
                                     std::span<const Vec3> points, const InterpolationOptions& options,
                                     InterpolationCache* cache) {
  switch (method) {
    case InterpolationMethod::kTrend: {
      TS_RETURN_IF_ERROR(CheckTrend(options));
      auto values = ValuesAt(options.trend_background, live, points, options, cache);
      if (!values.ok()) return values;
      FlameTrend::Fit(live, options.trend).Apply(points, *values);
      return values;
    }
    case InterpolationMethod::kPile: {
      TS_RETURN_IF_ERROR(CheckPileOptions(options));
      const PileInterpolator pile(live, options.pile_x_tolerance_m);
      std::vector<double> out;
      out.reserve(points.size());
      for (const Vec3& p : points) out.push_back(*pile.At(p));
      return out;
    }
    case InterpolationMethod::kIdw: {
      auto idw = IdwInterpolator::Create(live, options.idw);
      if (!idw.ok()) return idw.status();
      return idw->Evaluate(points);
    }
    case InterpolationMethod::kRbf: {
      auto rbf = RbfInterpolator::Create(live, options.rbf);
      if (!rbf.ok()) return rbf.status();
      return rbf->Evaluate(points);
    }
    case InterpolationMethod::kDelaunay: {
      auto delaunay = MakeDelaunay(live, options, cache);
      if (!delaunay.ok()) return delaunay.status();
      return delaunay->Evaluate(points);
    }
  }
  return Status::InvalidArgument("unknown interpolation method");
}

}  // namespace

Result<DelaunayInterpolator> InterpolationCache::Delaunay(std::span<const PointSample> samples,
                                                          const DelaunayOptions& options) {
  std::vector<std::shared_ptr<const internal::DelaunayMesh>> kept;
  {
    const ts::MutexLock lock(mutex_);
    kept = kept_;
  }
  // Triangulating happens outside the lock: concurrent frames of another live set do not wait.
  auto made = DelaunayInterpolator::Create(samples, options, kept);
  if (!made.ok()) return made;
  const ts::MutexLock lock(mutex_);
  const auto at = std::find(kept_.begin(), kept_.end(), made->mesh());
  if (at == kept_.end()) {
    ++built_;
    kept_.insert(kept_.begin(), made->mesh());
    if (kept_.size() > kKept) kept_.pop_back();
  } else {
    std::rotate(kept_.begin(), at, at + 1);
  }
  return made;
}

std::size_t InterpolationCache::triangulations_built() const {
  const ts::MutexLock lock(mutex_);
  return built_;
}

std::string_view InterpolationMethodName(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::kPile: return "pile";
    case InterpolationMethod::kIdw: return "idw";
    case InterpolationMethod::kRbf: return "rbf";
    case InterpolationMethod::kDelaunay: return "delaunay";
    case InterpolationMethod::kTrend: return "trend";
  }
  return "unknown";
}

Result<InterpolationMethod> ParseInterpolationMethod(std::string_view name) {
  for (InterpolationMethod m : kInterpolationMethods)
    if (InterpolationMethodName(m) == name) return m;
  return Status::InvalidArgument("unknown interpolation method '" + std::string(name) +
                                 "' (known: pile, idw, rbf, delaunay, trend)");
}

Status InterpolateInto(InterpolationMethod method, std::span<const PointSample> samples, const GridSpec& grid,
                       const InterpolationOptions& options, std::span<float> values,
                       std::span<float> nearest_sensor_m, InterpolationCache* cache) {
  return internal::GuardAllocation([&]() -> Status {
    TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
    if (values.size() != grid.size() || (!nearest_sensor_m.empty() && nearest_sensor_m.size() != grid.size()))
      return Status::InvalidArgument("output size differs from the grid's");
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    TS_RETURN_IF_ERROR(ValuesOntoGrid(method, *live, grid, options, values, cache));
    if (!nearest_sensor_m.empty()) internal::NearestSensorDistances(*live, grid, nearest_sensor_m);
    return Status::Ok();
  });
}

Result<InterpolatedField> Interpolate(InterpolationMethod method, std::span<const PointSample> samples,
                                      const GridSpec& grid, const InterpolationOptions& options,
                                      InterpolationCache* cache) {
  return internal::GuardAllocation([&]() -> Result<InterpolatedField> {
    TS_RETURN_IF_ERROR(internal::CheckGrid(grid));
    InterpolatedField field{{grid, std::vector<float>(grid.size())}, {grid, std::vector<float>(grid.size())}};
    TS_RETURN_IF_ERROR(
        InterpolateInto(method, samples, grid, options, field.values.values, field.nearest_sensor_m.values, cache));
    return field;
  });
}

Result<std::vector<double>> InterpolateAt(InterpolationMethod method, std::span<const PointSample> samples,
                                          std::span<const Vec3> points, const InterpolationOptions& options,
                                          InterpolationCache* cache) {
  return internal::GuardAllocation([&]() -> Result<std::vector<double>> {
    TS_RETURN_IF_ERROR(internal::CheckPoints(points));
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    return ValuesAt(method, *live, points, options, cache);
  });
}

Result<FlameTrend> FitTemperatureTrend(std::span<const PointSample> samples, const InterpolationOptions& options) {
  return internal::GuardAllocation([&]() -> Result<FlameTrend> {
    TS_RETURN_IF_ERROR(CheckTrend(options));
    auto live = internal::LiveSamples(samples);
    if (!live.ok()) return live.status();
    return FlameTrend::Fit(*live, options.trend);
  });
}

}  // namespace ts::core
