#include "dense_solve.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace ts::core::internal {

Status SolveDenseInPlace(std::span<double> a, std::span<double> b) {
  const std::size_t n = b.size();
  assert(a.size() == n * n);
  double scale = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  const double tiny = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * scale;

  for (std::size_t k = 0; k < n; ++k) {
    std::size_t pivot = k;
    for (std::size_t r = k + 1; r < n; ++r)
      if (std::abs(a[r * n + k]) > std::abs(a[pivot * n + k])) pivot = r;
    if (!(std::abs(a[pivot * n + k]) > tiny)) return Status::Internal("singular linear system");
    if (pivot != k) {
      std::swap_ranges(a.begin() + static_cast<std::ptrdiff_t>(k * n),
                       a.begin() + static_cast<std::ptrdiff_t>((k + 1) * n),
                       a.begin() + static_cast<std::ptrdiff_t>(pivot * n));
      std::swap(b[k], b[pivot]);
    }
    const double* row_k = &a[k * n];
    const double inv = 1.0 / row_k[k];
    for (std::size_t r = k + 1; r < n; ++r) {
      double* row = &a[r * n];
      const double l = row[k] * inv;
      if (l == 0) continue;  // the saddle system's zero block makes this common
      row[k] = l;
      for (std::size_t c = k + 1; c < n; ++c) row[c] -= l * row_k[c];
      b[r] -= l * b[k];
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    const double* row = &a[k * n];
    double sum = b[k];
    for (std::size_t c = k + 1; c < n; ++c) sum -= row[c] * b[c];
    b[k] = sum / row[k];
  }
  return Status::Ok();
}

}  // namespace ts::core::internal
