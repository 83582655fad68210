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

TrilinearCell::TrilinearCell(const ScalarField& field, const Vec3& p) {
  const GridSpec& g = field.grid;
  if (g.size() == 0 || field.values.size() != g.size()) return;
  int i, j, k;
  double f;
  Locate(p.x, g.origin.x, g.spacing.x, g.nx, i, f);
  Locate(p.y, g.origin.y, g.spacing.y, g.ny, j, f);
  Locate(p.z, g.origin.z, g.spacing.z, g.nz, k, f);
  const int i1 = std::min(i + 1, g.nx - 1), j1 = std::min(j + 1, g.ny - 1), k1 = std::min(k + 1, g.nz - 1);
  const int is[2] = {i, i1}, js[2] = {j, j1}, ks[2] = {k, k1};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const float v = field.values[g.Index(is[a], js[b], ks[c])];
        c_[a * 4 + b * 2 + c] = std::isfinite(v) ? static_cast<double>(v) : 0.0;
      }
  // Single-point axes (n == 1 or no spacing) have a zero inverse: their fraction stays 0.
  auto inv = [](double h, int n) { return n > 1 && h > 0 ? 1.0 / h : 0.0; };
  lo_ = g.Point(i, j, k);
  inv_spacing_ = {inv(g.spacing.x, g.nx), inv(g.spacing.y, g.ny), inv(g.spacing.z, g.nz)};
}

double TrilinearCell::At(const Vec3& p) const {
  const double fx = std::clamp((p.x - lo_.x) * inv_spacing_.x, 0.0, 1.0);
  const double fy = std::clamp((p.y - lo_.y) * inv_spacing_.y, 0.0, 1.0);
  const double fz = std::clamp((p.z - lo_.z) * inv_spacing_.z, 0.0, 1.0);
  const double c00 = c_[0] * (1 - fz) + c_[1] * fz, c01 = c_[2] * (1 - fz) + c_[3] * fz;
  const double c10 = c_[4] * (1 - fz) + c_[5] * fz, c11 = c_[6] * (1 - fz) + c_[7] * fz;
  const double c0 = c00 * (1 - fy) + c01 * fy, c1 = c10 * (1 - fy) + c11 * fy;
  return c0 * (1 - fx) + c1 * fx;
}

}  // namespace ts::core
