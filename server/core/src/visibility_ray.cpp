#include "ts/core/visibility_ray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ts/core/field_sampling.h"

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
  const Vec3& d = q.direction;
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (!std::isfinite(len) || len == 0) return Status::InvalidArgument("direction: must be a non-zero vector");
  if (!std::isfinite(q.origin.x) || !std::isfinite(q.origin.y) || !std::isfinite(q.origin.z))
    return Status::InvalidArgument("from: must be finite");
  if (!t.Contains(q.origin, 1e-9)) return Status::InvalidArgument("from: the point is outside the tunnel");
  if (!(q.visibility_factor > 0) || !std::isfinite(q.visibility_factor))
    return Status::InvalidArgument("visibility_factor: must be positive");
  if (!(q.max_distance_m > 0)) return Status::InvalidArgument("max_distance_m: must be positive");
  return Ray{q.origin, {d.x / len, d.y / len, d.z / len}};
}

double Extinction(const TrilinearSampler& f, const Ray& r, double s) { return std::max(0.0, f.At(r.At(s))); }

// The distances at which the ray crosses one axis's grid planes inside (0, s_end), increasing:
// only the planes between the ray's ends are visited, in the order the ray meets them.
void AxisCrossings(double o, double d, double origin, double h, int n, double s_end, std::vector<double>& out) {
  out.clear();
  if (n <= 1 || h <= 0 || d == 0) return;
  const double a = (o - origin) / h, b = (o + d * s_end - origin) / h;  // plane indices at the ends
  const int lo = std::max(0, static_cast<int>(std::ceil(std::min(a, b))));
  const int hi = std::min(n - 1, static_cast<int>(std::floor(std::max(a, b))));
  for (int k = 0; k <= hi - lo; ++k) {
    const int i = d > 0 ? lo + k : hi - k;
    const double t = (origin + i * h - o) / d;
    if (t > 0 && t < s_end) out.push_back(t);
  }
}

// The distances at which the ray crosses grid planes, in (0, s_end), sorted, with 0 and s_end:
// three increasing sequences merged in linear time, into per-thread buffers reused across rays.
const std::vector<double>& Breakpoints(const GridSpec& g, const Ray& r, double s_end) {
  thread_local std::vector<double> x, y, z, xy, s;
  AxisCrossings(r.o.x, r.d.x, g.origin.x, g.spacing.x, g.nx, s_end, x);
  AxisCrossings(r.o.y, r.d.y, g.origin.y, g.spacing.y, g.ny, s_end, y);
  AxisCrossings(r.o.z, r.d.z, g.origin.z, g.spacing.z, g.nz, s_end, z);
  xy.resize(x.size() + y.size());
  std::merge(x.begin(), x.end(), y.begin(), y.end(), xy.begin());
  s.resize(xy.size() + z.size() + 2);
  s.front() = 0.0;
  std::merge(xy.begin(), xy.end(), z.begin(), z.end(), s.begin() + 1);
  s.back() = s_end;
  return s;
}

// Exact integral of a cubic over [a, b] by two-point Gauss-Legendre. The piece lies in one grid cell,
// so its eight corner values are read once for both points.
double GaussIntegral(const TrilinearSampler& f, const Ray& r, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b), off = half / std::sqrt(3.0);
  const TrilinearSampler::Cell cell = f.CellAt(r.At(mid));
  return half * (std::max(0.0, cell.At(r.At(mid - off))) + std::max(0.0, cell.At(r.At(mid + off))));
}

// The s in [a, b] where tau_a + integral_a^s K = target. REQUIRES the target is reached by b.
double SolveCrossing(const TrilinearSampler& f, const Ray& r, double a, double b, double tau_a, double target) {
  double lo = a, hi = b, s = 0.5 * (a + b);
  for (int it = 0; it < 60; ++it) {
    const double g = tau_a + GaussIntegral(f, r, a, s) - target;
    if (std::abs(g) <= 1e-14 * std::max(1.0, target)) break;
    (g > 0 ? hi : lo) = s;
    const double k = Extinction(f, r, s);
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
  const std::vector<double>& s = Breakpoints(field.grid, r, limit);
  const TrilinearSampler sampler(field);
  double tau = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i] <= s[i - 1]) continue;
    const double piece = GaussIntegral(sampler, r, s[i - 1], s[i]);
    if (tau + piece >= q.visibility_factor)
      return Finish(r, SolveCrossing(sampler, r, s[i - 1], s[i], tau, q.visibility_factor), RayEnd::kThreshold,
                    q.visibility_factor);
    tau += piece;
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
