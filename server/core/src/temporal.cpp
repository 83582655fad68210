#include "ts/core/temporal.h"

#include <algorithm>
#include <cmath>

namespace ts::core {

std::optional<double> SampleAt(const Series& s, double t) {
  const auto& ts = s.times_s;
  const std::size_t n = std::min(ts.size(), s.values.size());
  if (n == 0 || !std::isfinite(t)) return std::nullopt;
  // First sample strictly after t; the one before it is at or before t.
  const std::size_t upper = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.begin() + n, t) - ts.begin());
  std::optional<std::size_t> before, after;
  for (std::size_t i = upper; i-- > 0;)
    if (std::isfinite(s.values[i])) { before = i; break; }
  for (std::size_t i = upper; i < n; ++i)
    if (std::isfinite(s.values[i])) { after = i; break; }
  if (before && after) {
    const double t0 = ts[*before], t1 = ts[*after];
    const double w = (t - t0) / (t1 - t0);
    return s.values[*before] + w * (static_cast<double>(s.values[*after]) - s.values[*before]);
  }
  if (before) return s.values[*before];
  if (after) return s.values[*after];
  return std::nullopt;
}

}  // namespace ts::core
