#include "ts/core/visibility_ray.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "ts/core/field_sampling.h"
#include "ts/core/query_checks.h"

namespace ts::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Ray {
  Vec3 o, d;  // d is a unit vector
  Vec3 At(double s) const { return {o.x + s * d.x, o.y + s * d.y, o.z + s * d.z}; }
};

struct Exit {
  double s = kInf;
  RayEnd reason = RayEnd::kCap;
};

// Where the ray leaves the tunnel box, and through which surface.
Exit ExitOf(const Ray& r, const Tunnel& t) {
  Exit e;
  auto consider = [&](double o, double d, double lo, double hi, RayEnd low_end, RayEnd high_end) {
    if (d > 0 && (hi - o) / d < e.s) e = {(hi - o) / d, high_end};
    if (d < 0 && (lo - o) / d < e.s) e = {(lo - o) / d, low_end};
  };
  consider(r.o.x, r.d.x, 0, t.length_m, RayEnd::kPortal, RayEnd::kPortal);
  consider(r.o.y, r.d.y, -t.width_m / 2, t.width_m / 2, RayEnd::kWall, RayEnd::kWall);
  consider(r.o.z, r.d.z, 0, t.height_m, RayEnd::kRoad, RayEnd::kCeiling);
  e.s = std::max(0.0, e.s);
  return e;
}

Result<Ray> Validate(const Tunnel& t, const RayQuery& q) {
  TS_RETURN_IF_ERROR(CheckDirection(q.direction));
  TS_RETURN_IF_ERROR(CheckInside(t, q.origin, kEyeToleranceM, "from point", "from_m"));
  const Vec3& d = q.direction;
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (!(q.visibility_factor > 0) || !std::isfinite(q.visibility_factor))
    return Status::InvalidArgument("visibility_factor: must be positive");
  if (!(q.max_distance_m > 0)) return Status::InvalidArgument("max_distance_m: must be positive");
  return Ray{q.origin, {d.x / len, d.y / len, d.z / len}};
}

double Extinction(const TrilinearSampler& f, const Ray& r, double s) { return std::max(0.0, f.At(r.At(s))); }

// Two doubles in one register (GCC and Clang vector extensions): the two Gauss nodes of a piece
// go through the trilinear formula together.
using Pair = double __attribute__((vector_size(16)));

// The trilinear field along one piece of the ray that lies in one grid cell: the eight corners
// (NaN read as 0) and, per axis, the fraction within the cell as w + s * du, clamped to [0, 1]
// (an axis outside the grid's extent, or with a single point, keeps its edge value).
struct CellPiece {
  double c[8];  // corner (a, b, c) at index a*4 + b*2 + c
  double w[3], du[3];

  // The field at two distances at once.
  Pair At(Pair s) const {
    const Pair zero = {0, 0}, one = {1, 1};
    Pair f[3];
    for (int a = 0; a < 3; ++a) {
      const Pair u = w[a] + s * du[a];
      f[a] = u < zero ? zero : (u > one ? one : u);
    }
    const Pair c00 = c[0] + f[2] * (c[1] - c[0]), c01 = c[2] + f[2] * (c[3] - c[2]);
    const Pair c10 = c[4] + f[2] * (c[5] - c[4]), c11 = c[6] + f[2] * (c[7] - c[6]);
    const Pair c0 = c00 + f[1] * (c01 - c00), c1 = c10 + f[1] * (c11 - c10);
    return c0 + f[0] * (c1 - c0);
  }
  double Extinction(double s) const {
    const Pair k = At(Pair{s, s});
    return std::max(0.0, k[0]);
  }

  // Exact integral over [a, b] of the cubic the trilinear field is along a straight line: two-point
  // Gauss-Legendre (K is clamped at 0 at the two nodes; a field of non-negative corners never is).
  double Integral(double a, double b) const {
    constexpr double kNode = 0.28867513459481287;  // 1 / (2 sqrt 3)
    const double h = b - a, mid = 0.5 * (a + b);
    const Pair zero = {0, 0};
    Pair k = At(Pair{mid - kNode * h, mid + kNode * h});
    k = k < zero ? zero : k;
    return 0.5 * h * (k[0] + k[1]);
  }
};

// Walks the grid cells a ray crosses (a 3-D DDA): per axis the next grid plane and the distance to
// it, so that each step costs a few comparisons and one multiply-add, not a division or a floor,
// and picks the axis without a branch (an oblique ray's next axis is unpredictable). The pieces
// come in order along the ray; a piece starting on a plane belongs to the cell the ray enters.
class CellWalk {
 public:
  CellWalk(const ScalarField& field, const Ray& r) : values_(field.values.data()) {
    const GridSpec& g = field.grid;
    const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
    const double origin[3] = {g.origin.x, g.origin.y, g.origin.z}, h[3] = {g.spacing.x, g.spacing.y, g.spacing.z};
    const int n[3] = {g.nx, g.ny, g.nz};
    const std::ptrdiff_t stride[3] = {static_cast<std::ptrdiff_t>(g.ny) * g.nz, g.nz, 1};
    std::ptrdiff_t used[3] = {0, 0, 0};  // 0 on constant axes: both corners are the same point
    for (int a = 0; a < 3; ++a) {
      Axis& x = axis_[a];
      piece_.w[a] = piece_.du[a] = 0;
      // An axis of one point (or an unusable spacing) is constant: index 0, both corners alike.
      if (n[a] <= 1 || !(h[a] > 0) || !std::isfinite(1.0 / h[a])) continue;
      const double inv = 1.0 / h[a], u0 = (o[a] - origin[a]) * inv;
      used[a] = stride[a];
      x.last_cell = n[a] - 2;
      x.stride = stride[a];
      // Plane p lies at s = (origin + p h - o) / d = first + p * per_plane.
      x.first = d[a] != 0 ? (origin[a] - o[a]) / d[a] : 0.0;
      x.per_plane = d[a] != 0 ? h[a] / d[a] : 0.0;
      // The cell of the first piece; on a plane, the one the ray goes into.
      const double below = d[a] < 0 ? std::ceil(u0) - 1 : std::floor(u0);
      x.cell = static_cast<int>(std::clamp(below, 0.0, static_cast<double>(x.last_cell)));
      if (d[a] > 0) {
        x.step = 1;
        x.enter = 0;  // past plane p going up: cell p
        x.plane = static_cast<int>(std::clamp(std::floor(u0) + 1, 0.0, static_cast<double>(n[a])));
        x.planes_end = n[a];  // planes 0 .. n-1 bound the grid's cells
      } else if (d[a] < 0) {
        x.step = -1;
        x.enter = -1;  // past plane p going down: cell p - 1
        x.plane = static_cast<int>(std::clamp(std::ceil(u0) - 1, -1.0, static_cast<double>(n[a] - 1)));
        x.planes_end = -1;
      }
      next_[a] = x.step != 0 && x.plane != x.planes_end ? x.first + x.plane * x.per_plane : kInf;
      offset_ += x.cell * x.stride;
      piece_.w[a] = u0 - x.cell;
      piece_.du[a] = d[a] * inv;
    }
    const std::ptrdiff_t di = used[0], dj = used[1], dk = used[2];
    const std::ptrdiff_t at[8] = {0, dk, dj, dj + dk, di, di + dk, di + dj, di + dj + dk};
    std::copy(at, at + 8, corner_);
  }

  // The distance at which the walk next crosses a plane (infinity when no plane is left).
  double NextCrossing() const { return std::min({next_[0], next_[1], next_[2]}); }

  // The current cell's piece of the field, its fractions as functions of the distance along the ray.
  const CellPiece& Piece() {
    const float* base = values_ + offset_;
    for (int c = 0; c < 8; ++c) {
      const float v = base[corner_[c]];
      piece_.c[c] = std::isfinite(v) ? static_cast<double>(v) : 0.0;
    }
    return piece_;
  }

  // Crosses the nearest plane (one axis; a tie is crossed on the next call, after an empty piece).
  void Cross() {
    const double t0 = next_[0], t1 = next_[1], t2 = next_[2];
    const double t01 = t1 < t0 ? t1 : t0;
    const int a = t2 < t01 ? 2 : (t1 < t0 ? 1 : 0);
    Axis& x = axis_[a];
    const int cell = std::clamp(x.plane + x.enter, 0, x.last_cell);
    offset_ += (cell - x.cell) * x.stride;
    piece_.w[a] += x.cell - cell;
    x.cell = cell;
    x.plane += x.step;
    next_[a] = x.plane != x.planes_end ? x.first + x.plane * x.per_plane : kInf;
  }

 private:
  struct Axis {
    int cell = 0, last_cell = 0, step = 0, enter = 0, plane = 0, planes_end = 0;
    std::ptrdiff_t stride = 0;
    double first = 0, per_plane = 0;
  };

  const float* values_;
  std::ptrdiff_t offset_ = 0;
  std::ptrdiff_t corner_[8] = {};
  Axis axis_[3];
  double next_[3] = {kInf, kInf, kInf};
  CellPiece piece_{};
};

// The s in [a, b] where tau_a + integral_a^s K = target, within one cell's piece. REQUIRES the
// target is reached by b. Safeguarded Newton: the derivative of the integral is K itself.
double SolveCrossing(const CellPiece& p, double a, double b, double tau_a, double target) {
  double lo = a, hi = b, s = 0.5 * (a + b);
  for (int it = 0; it < 60; ++it) {
    const double g = tau_a + p.Integral(a, s) - target;
    if (std::abs(g) <= 1e-14 * std::max(1.0, target)) break;
    (g > 0 ? hi : lo) = s;
    const double k = p.Extinction(s);
    double next = k > 0 ? s - g / k : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (hi - lo <= 1e-13 * std::max(1.0, b)) break;
    s = next;
  }
  return s;
}

RayResult Finish(const Ray& r, double s, RayEnd reason, double tau) { return {s, reason, r.At(s), tau}; }

// The end of the walk when the threshold was not reached before the limit.
RayResult Unreached(const Ray& r, const Exit& exit, double limit, double tau) {
  return Finish(r, limit, limit < exit.s ? RayEnd::kCap : exit.reason, tau);
}

}  // namespace

std::string_view RayEndName(RayEnd end) {
  switch (end) {
    case RayEnd::kThreshold: return "threshold";
    case RayEnd::kWall: return "wall";
    case RayEnd::kCeiling: return "ceiling";
    case RayEnd::kRoad: return "road";
    case RayEnd::kPortal: return "portal";
    case RayEnd::kCap: return "cap";
  }
  return "cap";
}

Result<RayResult> TraceVisibilityExact(const ScalarField& field, const Tunnel& tunnel, const RayQuery& q) {
  auto ray = Validate(tunnel, q);
  if (!ray.ok()) return ray.status();
  const Ray& r = *ray;
  const Exit exit = ExitOf(r, tunnel);
  const double limit = std::min(exit.s, q.max_distance_m);
  const GridSpec& g = field.grid;
  // No usable field: clean air, as TrilinearSampler reads it.
  if (g.size() == 0 || field.values.size() != g.size()) return Unreached(r, exit, limit, 0);
  CellWalk walk(field, r);
  double tau = 0, s0 = 0;
  while (s0 < limit) {
    const double s1 = std::min(walk.NextCrossing(), limit);
    if (s1 > s0) {
      const CellPiece& piece = walk.Piece();
      const double part = piece.Integral(s0, s1);
      if (tau + part >= q.visibility_factor)
        return Finish(r, SolveCrossing(piece, s0, s1, tau, q.visibility_factor), RayEnd::kThreshold,
                      q.visibility_factor);
      tau += part;
      s0 = s1;
    }
    if (s1 >= limit) break;
    walk.Cross();
  }
  return Unreached(r, exit, limit, tau);
}

Result<RayResult> TraceVisibilityFixedStep(const ScalarField& field, const Tunnel& tunnel, const RayQuery& q,
                                           double step_m) {
  if (!(step_m > 0) || !std::isfinite(step_m)) return Status::InvalidArgument("step_m: must be positive");
  auto ray = Validate(tunnel, q);
  if (!ray.ok()) return ray.status();
  const Ray& r = *ray;
  const Exit exit = ExitOf(r, tunnel);
  const double limit = std::min(exit.s, q.max_distance_m);
  // Without this, a tiny step takes forever, and one below the spacing of doubles near s0 never
  // advances at all (s0 + step_m == s0).
  if (limit / step_m > static_cast<double>(kMaxFixedSteps))
    return Status::ResourceExhausted("step_m: the ray would take more than " + std::to_string(kMaxFixedSteps) +
                                     " steps of this length; take a longer step");
  const TrilinearSampler sampler(field);
  double tau = 0, s0 = 0, k0 = Extinction(sampler, r, 0);
  while (s0 < limit) {
    const double s1 = std::min(limit, s0 + step_m), h = s1 - s0;
    const double k1 = Extinction(sampler, r, s1);
    const double piece = 0.5 * (k0 + k1) * h;
    if (tau + piece >= q.visibility_factor) {
      // tau(s0 + u) = tau + k0 u + (k1 - k0) u^2 / (2h): the crossing of the linear segment.
      // The root in the form without cancellation: 2 need / (k0 + sqrt(k0^2 + 4 a need)).
      const double need = q.visibility_factor - tau, a = 0.5 * (k1 - k0) / h;
      const double root = k0 + std::sqrt(std::max(0.0, k0 * k0 + 4 * a * need));
      double u = root > 0 ? 2 * need / root : h;
      u = std::clamp(std::isfinite(u) ? u : h, 0.0, h);
      return Finish(r, s0 + u, RayEnd::kThreshold, q.visibility_factor);
    }
    tau += piece;
    s0 = s1;
    k0 = k1;
  }
  return Unreached(r, exit, limit, tau);
}

}  // namespace ts::core
