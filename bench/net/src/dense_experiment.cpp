#include "dense_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"

namespace ts::bench {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The value at `t`: exact on a source sample, else linear between its neighbours, NaN when either
// is a dropout or t lies outside the source's record (no extrapolation: the source has none there).
float ValueAt(const core::Series& series, double t) {
  const auto& times = series.times_s;
  const auto upper = std::upper_bound(times.begin(), times.end(), t);
  if (upper == times.begin()) return kNaN;
  const std::size_t below = static_cast<std::size_t>(upper - times.begin()) - 1;
  if (times[below] == t) return series.values[below];
  if (upper == times.end()) return kNaN;
  const float a = series.values[below];
  const float b = series.values[below + 1];
  if (std::isnan(a) || std::isnan(b)) return kNaN;
  const double f = (t - times[below]) / (times[below + 1] - times[below]);
  return static_cast<float>(a + f * (static_cast<double>(b) - a));
}

core::Series ResampleSeries(const core::Series& series, const std::vector<double>& times) {
  core::Series out;
  out.times_s = times;
  out.values.reserve(times.size());
  for (double t : times) out.values.push_back(ValueAt(series, t));
  return out;
}

}  // namespace

Result<core::Experiment> Resample(const core::Experiment& source, const ResampleSpec& spec) {
  if (!(spec.step_s > 0) || !std::isfinite(spec.from_s) || !std::isfinite(spec.to_s) || spec.to_s < spec.from_s) {
    return Status::InvalidArgument("resampling needs a finite from_s <= to_s and a step > 0");
  }
  const auto steps = static_cast<std::size_t>(std::floor((spec.to_s - spec.from_s) / spec.step_s + 1e-9));
  std::vector<double> times;
  times.reserve(steps + 1);
  // From the index, not by summing steps, so that 600 + 600 * 1 is exactly 1200.
  for (std::size_t i = 0; i <= steps; ++i) times.push_back(spec.from_s + static_cast<double>(i) * spec.step_s);

  core::Experiment out;
  out.info = source.info;
  out.info.name = spec.name;
  std::ostringstream title;
  title << source.info.title << " (resampled every " << spec.step_s << " s, " << spec.from_s << " to " << spec.to_s
        << " s, for the benchmark)";
  out.info.title = title.str();
  for (const auto& sensor : source.sensors) {
    core::Sensor s = sensor;
    s.series = ResampleSeries(sensor.series, times);
    out.sensors.push_back(std::move(s));
  }
  for (const auto& signal : source.signals) {
    out.signals.push_back(core::Signal{signal.name, ResampleSeries(signal.series, times)});
  }
  return out;
}

Result<std::size_t> MakeDenseDatabase(const std::filesystem::path& bundle_dir, const ResampleSpec& spec,
                                      const std::filesystem::path& db_file) {
  auto source = import::ReadBundle(bundle_dir);
  if (!source.ok()) return source.status();
  auto dense = Resample(*source, spec);
  if (!dense.ok()) return dense.status();
  auto store = store::ExperimentStore::Open(db_file);
  if (!store.ok()) return store.status();
  TS_RETURN_IF_ERROR((*store)->Import(*dense));
  return dense->sensors.empty() ? std::size_t{0} : dense->sensors.front().series.times_s.size();
}

}  // namespace ts::bench
