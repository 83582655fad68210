#include "ts/core/delaunay_interpolation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ts/core/interpolation.h"

namespace ts::core {
namespace {

double Linear(const Vec3& p) { return 12 + 3 * p.x - 2 * p.y + 7 * p.z; }

// Sensors scattered through a box 0..40 x -4..4 x 0..7, plus its eight corners (so that the box is
// their hull), with values from `field`.
std::vector<PointSample> InBox(double (*field)(const Vec3&), int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, 40), uy(-4, 4), uz(0, 7);
  std::vector<PointSample> out;
  for (double x : {0.0, 40.0})
    for (double y : {-4.0, 4.0})
      for (double z : {0.0, 7.0}) out.push_back({{x, y, z}, field({x, y, z})});
  for (int i = 0; i < n; ++i) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    out.push_back({p, field(p)});
  }
  return out;
}

std::vector<Vec3> Points(int n, unsigned seed, Vec3 lo, Vec3 hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y), uz(lo.z, hi.z);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back({ux(rng), uy(rng), uz(rng)});
  return out;
}

Vec3 ClampToBox(const Vec3& p) {
  return {std::clamp(p.x, 0.0, 40.0), std::clamp(p.y, -4.0, 4.0), std::clamp(p.z, 0.0, 7.0)};
}

TEST(DelaunayInterpolatorTest, ExactAtTheSensorsAndOnALinearFieldInsideTheHull) {
  const auto samples = InBox(Linear, 60, 1);
  auto d = DelaunayInterpolator::Create(samples);
  ASSERT_TRUE(d.ok()) << d.status().ToString();
  EXPECT_EQ(d->dimension(), 3);
  std::vector<Vec3> at;
  for (const auto& s : samples) at.push_back(s.position);
  const auto inside = Points(500, 2, {0, -4, 0}, {40, 4, 7});
  at.insert(at.end(), inside.begin(), inside.end());
  auto values = d->Evaluate(at);
  ASSERT_TRUE(values.ok());
  for (std::size_t i = 0; i < at.size(); ++i) ASSERT_NEAR((*values)[i], Linear(at[i]), 1e-9) << i;
}

TEST(DelaunayInterpolatorTest, OutsideTheHullTakesTheNearestHullPoint) {
  // The hull is the box, and the nearest point of a box in any axis-scaled metric is the clamped
  // point: outside, the field is the linear field there.
  const auto samples = InBox(Linear, 60, 3);
  const auto outside = Points(500, 4, {-30, -20, -10}, {70, 20, 20});
  for (double y_scale : {1.0, 0.3}) {
    DelaunayOptions options;
    options.y_scale = y_scale;
    auto values = DelaunayInterpolator::Create(samples, options)->Evaluate(outside);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < outside.size(); ++i)
      ASSERT_NEAR((*values)[i], Linear(ClampToBox(outside[i])), 1e-8) << i << " y_scale " << y_scale;
  }
}

TEST(DelaunayInterpolatorTest, OutsideCanTakeTheNearestSensorInstead) {
  std::vector<PointSample> samples{{{0, 0, 0}, 1.0}, {{10, 0, 0}, 2.0}, {{0, 8, 0}, 3.0}, {{0, 0, 6}, 4.0}};
  DelaunayOptions options;
  options.y_scale = 1;
  options.outside = DelaunayOutside::kNearestSensor;
  auto values = DelaunayInterpolator::Create(samples, options)->Evaluate(std::vector<Vec3>{{12, 0, 0}, {-1, 9, 0}});
  ASSERT_TRUE(values.ok());
  EXPECT_EQ((*values)[0], 2.0);
  EXPECT_EQ((*values)[1], 3.0);
}

TEST(DelaunayInterpolatorTest, GridMatchesPointByPointEvaluation) {
  const auto samples = InBox([](const Vec3& p) { return 20 + 300 * std::exp(-0.01 * (p.x - 15) * (p.x - 15)) * p.z; },
                             80, 5);
  const GridSpec grid = GridSpec::Spanning({-5, -6, -1}, {45, 6, 8}, 26, 7, 10);
  auto d = DelaunayInterpolator::Create(samples);
  auto field = d->Evaluate(grid);
  ASSERT_TRUE(field.ok());
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) {
        // Each point alone: no walk to start from.
        auto one = d->Evaluate(std::vector<Vec3>{grid.Point(i, j, k)});
        ASSERT_NEAR(field->values[grid.Index(i, j, k)], (*one)[0], 1e-4 * (1 + std::abs((*one)[0])));
      }
}

TEST(DelaunayInterpolatorTest, CoplanarSensorsAreTriangulatedInTheirPlane) {
  // A centreline layout (every sensor at y = 0) with a field linear in x and z.
  std::vector<PointSample> samples;
  for (double x : {0.0, 10.0, 25.0, 40.0})
    for (double z : {0.5, 2.0, 4.0, 6.5}) samples.push_back({{x, 0, z}, 5 + 2 * x + 9 * z});
  auto d = DelaunayInterpolator::Create(samples);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->dimension(), 2);
  // Off the plane: its projection, so constant across; beyond the hull: its nearest point.
  auto values = d->Evaluate(std::vector<Vec3>{{17, 3, 3.3}, {17, -4, 3.3}, {50, 2, 3}, {20, 0, 9}});
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], 5 + 2 * 17 + 9 * 3.3, 1e-9);
  EXPECT_NEAR((*values)[1], 5 + 2 * 17 + 9 * 3.3, 1e-9);
  EXPECT_NEAR((*values)[2], 5 + 2 * 40 + 9 * 3, 1e-9);
  EXPECT_NEAR((*values)[3], 5 + 2 * 20 + 9 * 6.5, 1e-9);
}

TEST(DelaunayInterpolatorTest, CollinearSensorsInterpolateAlongTheirLine) {
  std::vector<PointSample> samples{{{0, 0, 2}, 10.0}, {{10, 0, 2}, 30.0}, {{30, 0, 2}, 20.0}};
  auto d = DelaunayInterpolator::Create(samples);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->dimension(), 1);
  auto values = d->Evaluate(std::vector<Vec3>{{5, 1, 0}, {20, -3, 7}, {-100, 0, 2}, {99, 0, 2}});
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], 20.0, 1e-12);
  EXPECT_NEAR((*values)[1], 25.0, 1e-12);
  EXPECT_EQ((*values)[2], 10.0);
  EXPECT_EQ((*values)[3], 20.0);
}

TEST(DelaunayInterpolatorTest, ASingleSensorAndCoincidentOnesGiveAConstant) {
  std::vector<PointSample> samples{{{3, 0, 1}, 40.0}, {{3, 0, 1.0004}, 60.0}};
  auto d = DelaunayInterpolator::Create(samples);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->dimension(), 0);
  EXPECT_EQ(d->site_count(), 1u);
  auto values = d->Evaluate(std::vector<Vec3>{{3, 0, 1}, {-1e6, 5, 5}});
  EXPECT_EQ((*values)[0], 50.0);
  EXPECT_EQ((*values)[1], 50.0);
}

TEST(DelaunayInterpolatorTest, NoLiveSensorIsAClearError) {
  std::vector<PointSample> samples{{{0, 0, 1}, NAN}, {{NAN, 0, 1}, 3.0}};
  auto d = DelaunayInterpolator::Create(samples);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().message(), "no live sensors at this instant");
}

TEST(DelaunayInterpolatorTest, RefusesScalesOutOfRange) {
  const auto samples = InBox(Linear, 5, 6);
  DelaunayOptions o;
  o.x_scale = 0;
  EXPECT_EQ(DelaunayInterpolator::Create(samples, o).status().code(), StatusCode::kInvalidArgument);
  o.x_scale = 1;
  o.y_scale = 1e5;
  EXPECT_EQ(DelaunayInterpolator::Create(samples, o).status().code(), StatusCode::kInvalidArgument);
}

TEST(DelaunayInterpolatorTest, TheCacheTriangulatesOncePerLiveSet) {
  auto samples = InBox(Linear, 30, 7);
  InterpolationCache cache;
  const GridSpec grid = GridSpec::Spanning({0, -4, 0}, {40, 4, 7}, 9, 3, 4);
  std::vector<float> values(grid.size());
  InterpolationOptions options;
  for (int frame = 0; frame < 3; ++frame) {
    for (auto& s : samples) s.value += 1;  // new values, same live sensors
    ASSERT_TRUE(InterpolateInto(InterpolationMethod::kDelaunay, samples, grid, options, values, {}, &cache).ok());
    EXPECT_NEAR(values[grid.Index(4, 1, 2)], Linear(grid.Point(4, 1, 2)) + frame + 1, 1e-4);
  }
  EXPECT_EQ(cache.triangulations_built(), 1u);
  samples[9].value = NAN;  // a dropout: another live set
  ASSERT_TRUE(InterpolateInto(InterpolationMethod::kDelaunay, samples, grid, options, values, {}, &cache).ok());
  EXPECT_EQ(cache.triangulations_built(), 2u);
  samples[9].value = 1;  // back: the first triangulation is still kept
  ASSERT_TRUE(InterpolateInto(InterpolationMethod::kDelaunay, samples, grid, options, values, {}, &cache).ok());
  EXPECT_EQ(cache.triangulations_built(), 2u);
}

}  // namespace
}  // namespace ts::core
