#include "affine_span.h"

#include <cmath>

namespace ts::core::internal {

std::vector<Direction> SpanningDirections(std::span<const double> x, std::span<const double> y,
                                          std::span<const double> z, const Direction& centre,
                                          double tolerance) {
  std::vector<Direction> basis;
  while (basis.size() < 3) {
    // The point farthest from the hull spanned so far; its offset, orthogonalised twice (for
    // rounding), becomes the next direction.
    double best = 0;
    Direction pick{};
    for (std::size_t i = 0; i < x.size(); ++i) {
      Direction r{x[i] - centre[0], y[i] - centre[1], z[i] - centre[2]};
      for (int pass = 0; pass < 2; ++pass)
        for (const Direction& e : basis) {
          const double dot = r[0] * e[0] + r[1] * e[1] + r[2] * e[2];
          for (int a = 0; a < 3; ++a) r[a] -= dot * e[a];
        }
      const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      if (len > best) {
        best = len;
        pick = {r[0] / len, r[1] / len, r[2] / len};
      }
    }
    if (!(best > tolerance)) break;
    basis.push_back(pick);
  }
  return basis;
}

}  // namespace ts::core::internal
