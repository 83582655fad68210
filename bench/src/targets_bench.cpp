// ts_bench_targets: the speed targets as Google Benchmark cases, on one thread:
//   six fields on a 100,000-point grid from 200 sensors with the pile method   (< 2 ms)
//   a visibility ray through ~200 cells                                          (< 5 us)
//   a 1 km route dose at 1 s steps                                                (< 5 ms)
// plus the same frame with the general methods and the default (trend), for context. The Memorial bundle is read from
// TS_BENCH_MEMORIAL (environment) or the repository's samples/memorial-615b.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "datasets.h"
#include "interpolation_bench.h"
#include "scenarios.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"
#include "ts/core/visibility_ray.h"

namespace ts::bench {
namespace {

const core::Experiment& Synthetic() {
  static const core::Experiment e = SyntheticExperiment(MemorialLikeFire(), 300, 1.5, 615);
  return e;
}

const core::Experiment& Memorial() {
  static const core::Experiment e = [] {
    const char* dir = std::getenv("TS_BENCH_MEMORIAL");
    auto m = LoadMemorial(dir ? dir : TS_BENCH_MEMORIAL_DEFAULT);
    if (!m.ok()) {
      std::fprintf(stderr, "ts_bench_targets: %s\n", m.status().ToString().c_str());
      std::exit(1);
    }
    return std::move(*m);
  }();
  return e;
}

void SixFields100k(benchmark::State& state) {
  const Variant v = InterpolationVariants()[static_cast<std::size_t>(state.range(0))];
  core::FieldModelOptions o;
  o.method = v.method;
  o.interpolation = v.options;
  auto model = core::FieldModel::Create(Synthetic(), o);
  const core::GridSpec grid = TunnelGrid(Synthetic().info.tunnel, GridSizes()[1]);
  // A frame loop as the server runs it: one GridValues whose buffers every frame reuses.
  core::GridValues frame;
  for (auto _ : state) {
    const Status status = model->OnGridInto(300, kSixFields, grid, /*with_nearest_sensor=*/false, frame);
    if (!status.ok()) state.SkipWithError(status.ToString().c_str());
    benchmark::DoNotOptimize(frame.fields.data());
  }
  state.SetLabel(v.name + ", " + std::to_string(Synthetic().sensors.size()) + " sensors, " +
                 std::to_string(grid.size()) + " points");
}
// pile, idw, rbf, delaunay, trend (the first five variants: the defaults the server uses; trend,
// the default method, is active here: the synthetic experiment states its fire and ventilation).
BENCHMARK(SixFields100k)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

struct RayScene {
  core::ScalarField extinction;
  core::RayQuery ray;
  int cells = 0;
};

const RayScene& Ray() {
  static const RayScene scene = [] {
    auto model = core::FieldModel::Create(Memorial());
    auto k = MemorialExtinction(*model, kVisibilityTime);
    if (!k.ok()) {
      std::fprintf(stderr, "ts_bench_targets: %s\n", k.status().ToString().c_str());
      std::exit(1);
    }
    RayScene s{std::move(*k), {}, 0};
    s.ray = RayThroughCells(s.extinction, 200, &s.cells);
    return s;
  }();
  return scene;
}

void VisibilityRay200Cells(benchmark::State& state) {
  const RayScene& s = Ray();
  const core::Tunnel& tunnel = Memorial().info.tunnel;
  for (auto _ : state) {
    auto r = core::TraceVisibilityExact(s.extinction, tunnel, s.ray);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel("exact, " + std::to_string(s.cells) + " cells");
}
BENCHMARK(VisibilityRay200Cells)->Unit(benchmark::kMicrosecond);

// The default method (trend since issue 14). state.range(0): 1 = the default FieldModel, which keeps the knots a walk prepared, so every
// iteration after the first finds them (a server answering many doses); 0 = every knot prepared
// afresh, as a first query meets them.
void RouteDose1km(benchmark::State& state) {
  core::FieldModelOptions options;
  if (state.range(0) == 0) options.knot_cache_bytes = 0;
  auto model = core::FieldModel::Create(Memorial(), options);
  const core::DoseQuery q = Route1km();
  std::size_t steps = 0;
  for (auto _ : state) {
    auto d = core::QueryRouteDose(*model, q);
    if (!d.ok()) {
      state.SkipWithError(d.status().ToString().c_str());
      break;
    }
    steps = d->dose.steps.size();
    benchmark::DoNotOptimize(d);
  }
  state.SetLabel(std::string(core::InterpolationMethodName(options.method)) + " (the default), Memorial 615B, " +
                 std::to_string(steps) + " steps, " +
                 (state.range(0) ? "kept knots" : "knots afresh"));
}
BENCHMARK(RouteDose1km)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ts::bench

BENCHMARK_MAIN();
