#include <cmath>

#include "ts/core/analysis.h"

namespace ts::core {

Result<CurveComparison> CompareCurves(std::span<const double> times_s, std::span<const float> a,
                                      std::span<const float> b, bool falls) {
  CurveComparison out;
  bool have_a = false, have_b = false;
  double sum_sq = 0;
  // Farther from the baseline in the quantity's direction: up, or down for a falling one.
  auto beyond = [falls](double v, double peak) { return falls ? v < peak : v > peak; };
  for (std::size_t t = 0; t < times_s.size(); ++t) {
    const bool fa = std::isfinite(a[t]), fb = std::isfinite(b[t]);
    if (fa && !have_a) have_a = true, out.baseline_a = out.peak_a = a[t], out.peak_a_time_s = times_s[t];
    if (fb && !have_b) have_b = true, out.baseline_b = out.peak_b = b[t], out.peak_b_time_s = times_s[t];
    if (fa && beyond(a[t], out.peak_a)) out.peak_a = a[t], out.peak_a_time_s = times_s[t];
    if (fb && beyond(b[t], out.peak_b)) out.peak_b = b[t], out.peak_b_time_s = times_s[t];
    if (fa && fb) {
      const double d = static_cast<double>(b[t]) - static_cast<double>(a[t]);
      sum_sq += d * d;
      ++out.samples;
    }
  }
  if (out.samples == 0) return Status::InvalidArgument("no sample where both curves have a value");
  out.rms_difference = std::sqrt(sum_sq / out.samples);
  const double da = std::abs(out.peak_a - out.baseline_a);
  const double db = std::abs(out.peak_b - out.baseline_b);
  if (da > 0) out.relative_difference = (db - da) / da;
  return out;
}

ComparisonSummary Summarize(std::span<const CurveComparison> comparisons) {
  ComparisonSummary s;
  s.comparisons = static_cast<int>(comparisons.size());
  int with_relative = 0;
  for (const CurveComparison& c : comparisons) {
    s.mean_time_shift_s += c.peak_b_time_s - c.peak_a_time_s;
    s.mean_rms_difference += c.rms_difference;
    if (!c.relative_difference) continue;
    ++with_relative;
    s.mean_relative_difference += *c.relative_difference;
    s.rms_relative_difference += *c.relative_difference * *c.relative_difference;
  }
  if (s.comparisons > 0) s.mean_time_shift_s /= s.comparisons, s.mean_rms_difference /= s.comparisons;
  if (with_relative > 0) {
    s.mean_relative_difference /= with_relative;
    s.rms_relative_difference = std::sqrt(s.rms_relative_difference / with_relative);
  }
  return s;
}

}  // namespace ts::core
