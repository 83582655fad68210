#include "ts/core/grid.h"

namespace ts::core {

GridSpec GridSpec::Spanning(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz) {
  auto step = [](double a, double b, int n) { return n > 1 ? (b - a) / (n - 1) : 0.0; };
  return GridSpec{lo, {step(lo.x, hi.x, nx), step(lo.y, hi.y, ny), step(lo.z, hi.z, nz)}, nx, ny, nz};
}

}  // namespace ts::core
