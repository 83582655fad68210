#include <algorithm>
#include <cmath>

#include "ts/core/analysis.h"

namespace ts::core {

namespace {

struct Peak {
  bool found = false;
  double baseline = 0, peak = 0, time_s = 0;
};

// The first finite value and the one farthest from it in the quantity's direction: up, or down for
// a falling one.
Peak PeakOf(std::span<const double> times_s, std::span<const float> values, bool falls) {
  Peak p;
  for (std::size_t t = 0; t < times_s.size(); ++t) {
    if (!std::isfinite(values[t])) continue;
    if (!p.found) p = {true, values[t], values[t], times_s[t]};
    if (falls ? values[t] < p.peak : values[t] > p.peak) p.peak = values[t], p.time_s = times_s[t];
  }
  return p;
}

}  // namespace

Result<CurveComparison> CompareCurves(std::span<const double> times_s, std::span<const float> a,
                                      std::span<const float> b, bool falls, std::span<const double> b_own_times_s,
                                      std::span<const float> b_own) {
  CurveComparison out;
  double sum_sq = 0;
  for (std::size_t t = 0; t < times_s.size(); ++t) {
    if (!std::isfinite(a[t]) || !std::isfinite(b[t])) continue;
    const double d = static_cast<double>(b[t]) - static_cast<double>(a[t]);
    sum_sq += d * d;
    ++out.samples;
  }
  if (out.samples == 0) return Status::InvalidArgument("no sample where both curves have a value");
  out.rms_difference = std::sqrt(sum_sq / out.samples);
  const Peak pa = PeakOf(times_s, a, falls);
  Peak pb = PeakOf(b_own_times_s, b_own, falls);
  if (!pb.found) pb = PeakOf(times_s, b, falls);
  out.baseline_a = pa.baseline, out.peak_a = pa.peak, out.peak_a_time_s = pa.time_s;
  out.baseline_b = pb.baseline, out.peak_b = pb.peak, out.peak_b_time_s = pb.time_s;
  const double da = std::abs(out.peak_a - out.baseline_a);
  const double db = std::abs(out.peak_b - out.baseline_b);
  constexpr double kNumericalZero = 1e-6;
  if (da > kNumericalZero * std::max({1.0, std::abs(out.baseline_a), std::abs(out.peak_a)}))
    out.relative_difference = (db - da) / da;
  return out;
}

ComparisonSummary Summarize(std::span<const CurveComparison> comparisons) {
  ComparisonSummary s;
  s.comparisons = static_cast<int>(comparisons.size());
  int with_relative = 0;
  double largest_rise = 0;
  for (const CurveComparison& c : comparisons) largest_rise = std::max(largest_rise, std::abs(c.peak_a - c.baseline_a));
  for (const CurveComparison& c : comparisons) {
    s.mean_time_shift_s += c.peak_b_time_s - c.peak_a_time_s;
    s.mean_rms_difference += c.rms_difference;
    if (!c.relative_difference || std::abs(c.peak_a - c.baseline_a) < kSummaryRiseFraction * largest_rise) continue;
    ++with_relative;
    s.mean_relative_difference += *c.relative_difference;
    s.rms_relative_difference += *c.relative_difference * *c.relative_difference;
  }
  if (s.comparisons > 0) s.mean_time_shift_s /= s.comparisons, s.mean_rms_difference /= s.comparisons;
  s.with_rise = with_relative;
  if (with_relative > 0) {
    s.mean_relative_difference /= with_relative;
    s.rms_relative_difference = std::sqrt(s.rms_relative_difference / with_relative);
  }
  return s;
}

}  // namespace ts::core
