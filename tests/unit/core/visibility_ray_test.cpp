#include "ts/core/visibility_ray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "ts/core/field_sampling.h"

namespace ts::core {
namespace {

const Tunnel kTunnel{100, 10, 10, "rectangular"};
constexpr double kLn10 = std::numbers::ln10;

// A field over the whole tunnel that depends on x only: k(x) sampled every `dx` from `x0`.
template <typename F>
ScalarField AlongX(F k, double x0, double dx, int nx) {
  ScalarField f{GridSpec{{x0, -5, 0}, {dx, 10, 10}, nx, 2, 2}, {}};
  f.values.resize(f.grid.size());
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < 2; ++j)
      for (int l = 0; l < 2; ++l) f.values[f.grid.Index(i, j, l)] = static_cast<float>(k(x0 + i * dx));
  return f;
}

ScalarField Uniform(double k) { return AlongX([k](double) { return k; }, 0, 10, 11); }

RayQuery Along(Vec3 dir, Vec3 from = {0, 0, 5}, double c = 3.0, double cap = 1000.0) { return {from, dir, c, cap}; }

TEST(VisibilityRayTest, VectorV1UniformSmokeIsJinsLaw) {
  auto r = TraceVisibilityExact(Uniform(0.1 * kLn10), kTunnel, Along({1, 0, 0}));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->distance_m, 13.028834, 1e-6);
  EXPECT_EQ(r->reason, RayEnd::kThreshold);
  auto lit = TraceVisibilityExact(Uniform(0.1 * kLn10), kTunnel, Along({1, 0, 0}, {0, 0, 5}, 8.0));
  EXPECT_NEAR(lit->distance_m, 34.743559, 1e-6);
}

TEST(VisibilityRayTest, VectorV2DenserSmokeBeyondTenMetres) {
  // Grid points straddle x = 10 symmetrically, so the ramp integrates to the step exactly.
  auto f = AlongX([](double x) { return (x < 10 ? 0.05 : 0.5) * kLn10; }, -0.0005, 0.001, 40001);
  auto r = TraceVisibilityExact(f, kTunnel, Along({1, 0, 0}));
  EXPECT_NEAR(r->distance_m, 11.605767, 1e-6);
}

TEST(VisibilityRayTest, VectorV4PiecewiseLinearWithExactCrossing) {
  const double d[] = {0.02, 0.02, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.5, 0.5, 0.5, 0.5};
  auto f = AlongX([&](double x) { return d[static_cast<int>(std::lround(x / 1.25))] * kLn10; }, 0, 1.25, 13);
  auto r = TraceVisibilityExact(f, kTunnel, Along({1, 0, 0}));
  EXPECT_NEAR(r->distance_m, 9.176517, 1e-6);
}

TEST(VisibilityRayTest, VectorV5ObliqueRayMeasuresAlongTheRay) {
  const double a = std::numbers::pi / 6;
  auto r = TraceVisibilityExact(Uniform(0.1 * kLn10), kTunnel, Along({std::cos(a), std::sin(a) * 0.1, 0}));
  // Nearly along x with a small y part, so the ray stays inside the 10 m width.
  auto oblique = TraceVisibilityExact(Uniform(0.1 * kLn10), kTunnel, Along({std::cos(a), 0, std::sin(a)}, {0, 0, 0}));
  EXPECT_NEAR(oblique->distance_m, 13.028834, 1e-6);
  EXPECT_NEAR(oblique->end.x, 11.283302, 1e-6);
  EXPECT_NEAR(r->distance_m, 13.028834, 1e-6);
}

TEST(VisibilityRayTest, LinearFieldMatchesTheClosedForm) {
  const double a = 0.0625, b = 0.015625;  // K = a + b x, exact in float32 at every grid point
  auto f = AlongX([&](double x) { return a + b * x; }, 0, 2.0, 51);
  auto r = TraceVisibilityExact(f, kTunnel, Along({1, 0, 0}));
  const double s = (-a + std::sqrt(a * a + 2 * b * 3.0)) / b;
  EXPECT_NEAR(r->distance_m, s, 1e-9 * s);
  EXPECT_NEAR(r->optical_depth, 3.0, 1e-12);
}

TEST(VisibilityRayTest, FixedStepConvergesToExact) {
  // A grid much finer than the steps, so that the fixed step cannot land on every kink.
  auto f = AlongX([](double x) { return 0.02 + 0.001 * x * x; }, 0, 0.05, 2001);
  const double exact = TraceVisibilityExact(f, kTunnel, Along({1, 0, 0}))->distance_m;
  double previous_error = 1e9;
  for (double step : {2.0, 0.7, 0.2}) {
    const double e = std::abs(TraceVisibilityFixedStep(f, kTunnel, Along({1, 0, 0}), step)->distance_m - exact);
    EXPECT_LT(e, previous_error);
    previous_error = e;
  }
  EXPECT_LT(previous_error, 1e-3);
}

TEST(VisibilityRayTest, CleanAirEndsAtTheCapOrTheSurface) {
  auto cap = TraceVisibilityExact(Uniform(0), kTunnel, Along({1, 0, 0}, {0, 0, 5}, 3, 30));
  EXPECT_EQ(cap->reason, RayEnd::kCap);
  EXPECT_DOUBLE_EQ(cap->distance_m, 30);
  auto portal = TraceVisibilityExact(Uniform(0), kTunnel, Along({-1, 0, 0}, {20, 0, 5}));
  EXPECT_EQ(portal->reason, RayEnd::kPortal);
  EXPECT_NEAR(portal->distance_m, 20, 1e-12);
  EXPECT_EQ(TraceVisibilityExact(Uniform(0), kTunnel, Along({0, 1, 0}, {20, 0, 5}))->reason, RayEnd::kWall);
  EXPECT_EQ(TraceVisibilityExact(Uniform(0), kTunnel, Along({0, 0, 1}, {20, 0, 5}))->reason, RayEnd::kCeiling);
  EXPECT_EQ(TraceVisibilityExact(Uniform(0), kTunnel, Along({0, 0, -1}, {20, 0, 5}))->reason, RayEnd::kRoad);
}

TEST(VisibilityRayTest, OpaqueSmokeEndsAtOnce) {
  auto r = TraceVisibilityExact(Uniform(1e4), kTunnel, Along({1, 0, 0}, {50, 0, 5}));
  EXPECT_NEAR(r->distance_m, 3e-4, 1e-12);
  EXPECT_EQ(r->reason, RayEnd::kThreshold);
}

TEST(VisibilityRayTest, StartingOnAWallLookingOutIsZero) {
  auto r = TraceVisibilityExact(Uniform(0), kTunnel, Along({0, 1, 0}, {20, 5, 5}));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->distance_m, 0);
  EXPECT_EQ(r->reason, RayEnd::kWall);
}

// The optical depth along a ray computed independently of the cell walk: every grid plane's
// crossing found by brute force and sorted, then each piece integrated by three-point Gauss (exact
// for the cubic a trilinear field is along a line) of SampleTrilinear, the field's definition.
double ReferenceDepth(const ScalarField& f, Vec3 o, Vec3 d, double length) {
  const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  d = {d.x / n, d.y / n, d.z / n};
  const GridSpec& g = f.grid;
  std::vector<double> cuts{0, length};
  auto planes = [&](double oa, double da, double origin, double h, int count) {
    for (int i = 0; i < count && da != 0; ++i) {
      const double t = (origin + i * h - oa) / da;
      if (t > 0 && t < length) cuts.push_back(t);
    }
  };
  planes(o.x, d.x, g.origin.x, g.spacing.x, g.nx);
  planes(o.y, d.y, g.origin.y, g.spacing.y, g.ny);
  planes(o.z, d.z, g.origin.z, g.spacing.z, g.nz);
  std::sort(cuts.begin(), cuts.end());
  auto k = [&](double s) { return std::max(0.0, SampleTrilinear(f, {o.x + s * d.x, o.y + s * d.y, o.z + s * d.z})); };
  const double node = std::sqrt(0.6);
  double sum = 0;
  for (std::size_t i = 1; i < cuts.size(); ++i) {
    const double m = 0.5 * (cuts[i] + cuts[i - 1]), h = 0.5 * (cuts[i] - cuts[i - 1]);
    sum += h * (5 * k(m - node * h) + 8 * k(m) + 5 * k(m + node * h)) / 9;
  }
  return sum;
}

TEST(VisibilityRayTest, CellWalkMatchesBruteForceOnARandomField) {
  // A grid smaller than the tunnel (the ray leaves it, where the field keeps its edge values), with
  // holes, walked along oblique rays in both senses, from a grid plane and from inside a cell.
  ScalarField f{GridSpec{{10, -3, 1}, {0.7, 0.5, 0.45}, 40, 13, 15}, {}};
  for (std::size_t i = 0; i < f.grid.size(); ++i)
    f.values.push_back(i % 53 == 0 ? NAN : static_cast<float>(0.05 + 0.04 * ((i * 7919) % 101) / 100.0));
  const Vec3 starts[] = {{10.7, -3, 1.45}, {24.33, 0.71, 4.02}, {5, 4.5, 9}, {38.0, -2.5, 2.2}};
  const Vec3 dirs[] = {{1, 0.13, 0.07}, {-1, 0.3, -0.2}, {0.2, -1, 0.5}, {0.01, 0.02, 1}, {1, 0, 0}, {-0.7, -0.7, 0}};
  for (const Vec3& o : starts)
    for (const Vec3& d : dirs) {
      auto r = TraceVisibilityExact(f, kTunnel, Along(d, o, 1e9, 25));
      ASSERT_TRUE(r.ok());
      ASSERT_NE(r->reason, RayEnd::kThreshold);
      const double want = ReferenceDepth(f, o, d, r->distance_m);
      EXPECT_NEAR(r->optical_depth, want, 1e-9 * std::max(1.0, want)) << o.x << " " << d.x << " " << d.y;
      // The same ray with C at half the depth it reaches: the crossing is where half is reached.
      if (want <= 0) continue;
      auto half = TraceVisibilityExact(f, kTunnel, Along(d, o, want / 2, 25));
      ASSERT_EQ(half->reason, RayEnd::kThreshold);
      EXPECT_NEAR(ReferenceDepth(f, o, d, half->distance_m), want / 2, 1e-9 * want);
    }
}

TEST(VisibilityRayTest, BadQueriesAreErrors) {
  EXPECT_FALSE(TraceVisibilityExact(Uniform(0), kTunnel, Along({0, 0, 0})).ok());
  EXPECT_FALSE(TraceVisibilityExact(Uniform(0), kTunnel, Along({1, 0, 0}, {-3, 0, 5})).ok());
  EXPECT_FALSE(TraceVisibilityExact(Uniform(0), kTunnel, Along({1, 0, 0}, {NAN, 0, 5})).ok());
  EXPECT_FALSE(TraceVisibilityFixedStep(Uniform(0), kTunnel, Along({1, 0, 0}), 0).ok());
}

}  // namespace
}  // namespace ts::core

#include "ts/core/field_sampling.h"

namespace ts::core {
namespace {

TEST(TrilinearSamplerTest, EqualsSampleTrilinearEverywhere) {
  ScalarField f{GridSpec{{0, -1, 0}, {2, 1, 0.5}, 4, 3, 5}, {}};
  for (std::size_t i = 0; i < f.grid.size(); ++i) f.values.push_back(static_cast<float>((i * 7919) % 97));
  const TrilinearSampler sampler(f);
  const TrilinearSampler::Cell cell = sampler.CellAt({3.0, -0.5, 1.2});
  for (Vec3 p : {Vec3{2.1, -0.9, 1.01}, Vec3{3.9, -0.01, 1.49}, Vec3{3.0, -0.5, 1.2}})
    EXPECT_NEAR(cell.At(p), SampleTrilinear(f, p), 1e-12);  // inside the cell
  for (Vec3 p : {Vec3{-5, -3, -1}, Vec3{0, -1, 0}, Vec3{6, 1, 2}, Vec3{9, 4, 7}, Vec3{4.5, 0.3, 0.7}})
    EXPECT_NEAR(sampler.At(p), SampleTrilinear(f, p), 1e-12);  // anywhere, clamped outside
}

// Found by fuzzing (tests/fuzz, target service): a step below the spacing of doubles along the ray
// never advanced it, and the call never returned.
TEST(VisibilityRayTest, StepTooShortForTheRayIsResourceExhausted) {
  const double fuzzed_step = std::bit_cast<double>(std::uint64_t{0x29e0000000000000});  // 5.45e-107 m
  for (double step : {fuzzed_step, 1e-9}) {
    auto r = TraceVisibilityFixedStep(Uniform(0), kTunnel, Along({1, 0, 0}), step);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
    EXPECT_TRUE(r.status().message().starts_with("step_m:")) << r.status().message();
  }
  // The ray runs 100 m to the portal: a million steps of 0.1 mm is the most allowed.
  EXPECT_TRUE(TraceVisibilityFixedStep(Uniform(0), kTunnel, Along({1, 0, 0}), 1e-4).ok());
}

}  // namespace
}  // namespace ts::core
