#include "ts/core/field_sampling.h"

#include <algorithm>
#include <cmath>

namespace ts::core {
namespace {

// Cell index and fraction along one axis, clamped to [0, n-1].
void Locate(double p, double origin, double spacing, int n, int& i, double& f) {
  if (n <= 1 || spacing <= 0) {
    i = 0;
    f = 0;
    return;
  }
  const double u = std::clamp((p - origin) / spacing, 0.0, static_cast<double>(n - 1));
  i = std::min(static_cast<int>(u), n - 2);
  f = u - i;
}

}  // namespace

double SampleTrilinear(const ScalarField& field, const Vec3& p) {
  const GridSpec& g = field.grid;
  if (g.size() == 0 || field.values.size() != g.size()) return 0;
  int i, j, k;
  double fx, fy, fz;
  Locate(p.x, g.origin.x, g.spacing.x, g.nx, i, fx);
  Locate(p.y, g.origin.y, g.spacing.y, g.ny, j, fy);
  Locate(p.z, g.origin.z, g.spacing.z, g.nz, k, fz);
  const int i1 = std::min(i + 1, g.nx - 1), j1 = std::min(j + 1, g.ny - 1), k1 = std::min(k + 1, g.nz - 1);
  auto v = [&](int a, int b, int c) {
    const float x = field.values[g.Index(a, b, c)];
    return std::isfinite(x) ? static_cast<double>(x) : 0.0;
  };
  const double c00 = v(i, j, k) * (1 - fz) + v(i, j, k1) * fz;
  const double c01 = v(i, j1, k) * (1 - fz) + v(i, j1, k1) * fz;
  const double c10 = v(i1, j, k) * (1 - fz) + v(i1, j, k1) * fz;
  const double c11 = v(i1, j1, k) * (1 - fz) + v(i1, j1, k1) * fz;
  const double c0 = c00 * (1 - fy) + c01 * fy;
  const double c1 = c10 * (1 - fy) + c11 * fy;
  return c0 * (1 - fx) + c1 * fx;
}

TrilinearSampler::TrilinearSampler(const ScalarField& field) : field_(&field) {
  const GridSpec& g = field.grid;
  valid_ = g.size() > 0 && field.values.size() == g.size();
  auto inv = [](double h, int n) { return n > 1 && h > 0 ? 1.0 / h : 0.0; };
  inv_spacing_ = {inv(g.spacing.x, g.nx), inv(g.spacing.y, g.ny), inv(g.spacing.z, g.nz)};
}

TrilinearSampler::Cell TrilinearSampler::CellAt(const Vec3& p) const {
  Cell cell;
  if (!valid_) return cell;
  const GridSpec& g = field_->grid;
  // The lower corner's index per axis, clamped to [0, n-2] (0 on single-point axes).
  auto index = [](double q, double origin, double inv, int n) {
    if (inv == 0) return 0;
    const double u = std::clamp((q - origin) * inv, 0.0, static_cast<double>(n - 1));
    return std::min(static_cast<int>(u), n - 2);
  };
  const int i = index(p.x, g.origin.x, inv_spacing_.x, g.nx);
  const int j = index(p.y, g.origin.y, inv_spacing_.y, g.ny);
  const int k = index(p.z, g.origin.z, inv_spacing_.z, g.nz);
  const std::size_t di = g.nx > 1 ? static_cast<std::size_t>(g.ny) * g.nz : 0;
  const std::size_t dj = g.ny > 1 ? static_cast<std::size_t>(g.nz) : 0;
  const std::size_t dk = g.nz > 1 ? 1 : 0;
  const float* base = field_->values.data() + g.Index(i, j, k);
  const std::size_t offsets[8] = {0, dk, dj, dj + dk, di, di + dk, di + dj, di + dj + dk};
  for (int c = 0; c < 8; ++c) {
    const float v = base[offsets[c]];
    cell.c[c] = std::isfinite(v) ? static_cast<double>(v) : 0.0;
  }
  cell.lo = g.Point(i, j, k);
  cell.inv_spacing = inv_spacing_;
  return cell;
}

double TrilinearSampler::Cell::At(const Vec3& p) const {
  const double fx = std::clamp((p.x - lo.x) * inv_spacing.x, 0.0, 1.0);
  const double fy = std::clamp((p.y - lo.y) * inv_spacing.y, 0.0, 1.0);
  const double fz = std::clamp((p.z - lo.z) * inv_spacing.z, 0.0, 1.0);
  const double c00 = c[0] * (1 - fz) + c[1] * fz, c01 = c[2] * (1 - fz) + c[3] * fz;
  const double c10 = c[4] * (1 - fz) + c[5] * fz, c11 = c[6] * (1 - fz) + c[7] * fz;
  const double c0 = c00 * (1 - fy) + c01 * fy, c1 = c10 * (1 - fy) + c11 * fy;
  return c0 * (1 - fx) + c1 * fx;
}

}  // namespace ts::core
