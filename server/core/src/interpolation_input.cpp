#include "interpolation_input.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::core::internal {
namespace {

bool Finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

bool InRange(const Vec3& p) {
  return std::abs(p.x) <= kMaxCoordinateM && std::abs(p.y) <= kMaxCoordinateM &&
         std::abs(p.z) <= kMaxCoordinateM;
}

}  // namespace

Result<std::vector<PointSample>> LiveSamples(std::span<const PointSample> samples) {
  std::vector<PointSample> live;
  live.reserve(samples.size());
  for (const PointSample& s : samples) {
    if (!std::isfinite(s.value) || !Finite(s.position)) continue;
    if (!InRange(s.position)) return Status::InvalidArgument("sensor position out of range");
    live.push_back(s);
  }
  if (live.empty()) return Status::InvalidArgument("no live sensors at this instant");
  return live;
}

Status CheckPoints(std::span<const Vec3> points) {
  for (const Vec3& p : points)
    if (!Finite(p) || !InRange(p)) return Status::InvalidArgument("query point not finite or out of range");
  return Status::Ok();
}

Status CheckGrid(const GridSpec& grid) {
  if (grid.nx < 0 || grid.ny < 0 || grid.nz < 0) return Status::InvalidArgument("negative grid size");
  if (static_cast<double>(grid.nx) * grid.ny * grid.nz > kMaxGridPoints)
    return Status::ResourceExhausted("grid larger than 2^26 points");
  if (!Finite(grid.origin) || !Finite(grid.spacing)) return Status::InvalidArgument("grid not finite");
  const Vec3 far{grid.origin.x + std::max(grid.nx - 1, 0) * grid.spacing.x,
                 grid.origin.y + std::max(grid.ny - 1, 0) * grid.spacing.y,
                 grid.origin.z + std::max(grid.nz - 1, 0) * grid.spacing.z};
  if (!InRange(grid.origin) || !Finite(far) || !InRange(far))
    return Status::InvalidArgument("grid out of range");
  return Status::Ok();
}

Status CheckXScale(double x_scale) {
  if (!(x_scale >= kMinXScale && x_scale <= kMaxXScale))
    return Status::InvalidArgument("x_scale must lie in [0.001, 1000]");
  return Status::Ok();
}

Status CheckYScale(double y_scale) {
  if (!(y_scale >= kMinXScale && y_scale <= kMaxXScale))
    return Status::InvalidArgument("y_scale must lie in [0.001, 1000]");
  return Status::Ok();
}

float ToFieldValue(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return static_cast<float>(std::clamp(v, -kMax, kMax));
}

}  // namespace ts::core::internal
