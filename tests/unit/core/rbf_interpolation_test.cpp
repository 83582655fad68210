#include "ts/core/rbf_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace ts::core {
namespace {

double Linear(const Vec3& p) { return 20.0 + 3.0 * p.x - 1.5 * p.y - 7.5 * p.z; }
double Curved(const Vec3& p) { return 20 + 300 * std::exp(-0.002 * (p.x - 40) * (p.x - 40)) * p.z / 7 + 2 * p.y; }

std::vector<Vec3> RandomPoints(int n, unsigned seed, Vec3 lo, Vec3 hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y), uz(lo.z, hi.z);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back({ux(rng), uy(rng), uz(rng)});
  return out;
}

std::vector<PointSample> Sample(const std::vector<Vec3>& at, double (*field)(const Vec3&)) {
  std::vector<PointSample> out;
  for (const Vec3& p : at) out.push_back({p, field(p)});
  return out;
}

const std::vector<Vec3> kTunnel = RandomPoints(60, 1, {0, -5, 0}, {100, 5, 7});
const std::vector<Vec3> kFarAndNear = RandomPoints(200, 2, {-1000, -500, -500}, {1100, 500, 500});

// Evaluates an RBF built from `samples` at `points`, failing the test on an error.
std::vector<double> Eval(const std::vector<PointSample>& samples, const std::vector<Vec3>& points,
                         RbfOptions options = {}) {
  auto rbf = RbfInterpolator::Create(samples, options);
  EXPECT_TRUE(rbf.ok()) << rbf.status().ToString();
  if (!rbf.ok()) return {};
  auto values = rbf->Evaluate(points);
  EXPECT_TRUE(values.ok());
  return values.ok() ? *values : std::vector<double>{};
}

TEST(RbfInterpolatorTest, InterpolatesScatteredSamplesExactly) {
  const auto samples = Sample(kTunnel, Curved);
  const auto values = Eval(samples, kTunnel);
  ASSERT_EQ(values.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_NEAR(values[i], samples[i].value, 1e-9);
}

TEST(RbfInterpolatorTest, ReproducesALinearFieldEverywhere) {
  const auto values = Eval(Sample(kTunnel, Linear), kFarAndNear);
  ASSERT_EQ(values.size(), kFarAndNear.size());
  for (std::size_t i = 0; i < kFarAndNear.size(); ++i) EXPECT_NEAR(values[i], Linear(kFarAndNear[i]), 1e-8);
}

TEST(RbfInterpolatorTest, ReproducesALinearFieldInAnAnisotropicMetric) {
  RbfOptions options;
  options.x_scale = 0.05;
  const auto values = Eval(Sample(kTunnel, Linear), kFarAndNear, options);
  ASSERT_EQ(values.size(), kFarAndNear.size());
  for (std::size_t i = 0; i < kFarAndNear.size(); ++i) EXPECT_NEAR(values[i], Linear(kFarAndNear[i]), 1e-8);
}

TEST(RbfInterpolatorTest, CoplanarSensorsKeepTheTwoInPlaneDirections) {
  std::vector<Vec3> centreline = kTunnel;
  for (Vec3& p : centreline) p.y = 0;
  const auto samples = Sample(centreline, [](const Vec3& p) { return 20.0 + 3.0 * p.x - 7.5 * p.z; });
  auto rbf = RbfInterpolator::Create(samples);
  ASSERT_TRUE(rbf.ok());
  EXPECT_EQ(rbf->polynomial_terms(), 3);
  auto values = rbf->Evaluate(std::vector<Vec3>{{30, 2, 3}, {30, -2, 3}, {150, 4, -10}});
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], 20.0 + 90 - 22.5, 1e-8);
  EXPECT_NEAR((*values)[1], 20.0 + 90 - 22.5, 1e-8);
  EXPECT_NEAR((*values)[2], 20.0 + 450 + 75, 1e-8);
}

TEST(RbfInterpolatorTest, TiltedCoplanarSensorsKeepTwoDirections) {
  std::vector<Vec3> plane = RandomPoints(30, 3, {0, -5, 0}, {20, 5, 0});
  for (Vec3& p : plane) p.z = 5 - 0.5 * p.x;  // a plane not aligned with the axes
  auto rbf = RbfInterpolator::Create(Sample(plane, Linear));
  ASSERT_TRUE(rbf.ok());
  EXPECT_EQ(rbf->polynomial_terms(), 3);
  std::vector<Vec3> on_plane = RandomPoints(20, 4, {-30, -20, 0}, {50, 20, 0});
  for (Vec3& p : on_plane) p.z = 5 - 0.5 * p.x;
  auto values = rbf->Evaluate(on_plane);
  ASSERT_TRUE(values.ok());
  for (std::size_t i = 0; i < on_plane.size(); ++i) EXPECT_NEAR((*values)[i], Linear(on_plane[i]), 1e-8);
}

TEST(RbfInterpolatorTest, CollinearSensorsKeepOneDirection) {
  std::vector<PointSample> samples;
  for (double t : {0.0, 1.0, 2.5, 4.0, 7.0}) samples.push_back({{10 * t, 0, 0.5 * t}, 5.0 + 2.0 * t});
  auto rbf = RbfInterpolator::Create(samples);
  ASSERT_TRUE(rbf.ok());
  EXPECT_EQ(rbf->polynomial_terms(), 2);
  auto values = rbf->Evaluate(std::vector<Vec3>{{15, 0, 0.75}, {-100, 0, -5}, {30, 8, -2}});
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], 8.0, 1e-9);   // on the line: exactly linear
  EXPECT_NEAR((*values)[1], -15.0, 1e-9);
  EXPECT_TRUE(std::isfinite((*values)[2]));
}

TEST(RbfInterpolatorTest, ASingleSensorIsAConstantField) {
  auto rbf = RbfInterpolator::Create(std::vector<PointSample>{{{3, 1, 2}, -17.25}});
  ASSERT_TRUE(rbf.ok());
  EXPECT_EQ(rbf->polynomial_terms(), 1);
  auto values = rbf->Evaluate(std::vector<Vec3>{{3, 1, 2}, {1e8, -1e8, 3}});
  ASSERT_TRUE(values.ok());
  EXPECT_EQ((*values)[0], -17.25);
  EXPECT_EQ((*values)[1], -17.25);
}

TEST(RbfInterpolatorTest, TwoSensorsAreBothInterpolated) {
  std::vector<PointSample> samples{{{0, 0, 1}, 10.0}, {{8, 0, 1}, 50.0}};
  const auto values = Eval(samples, {{0, 0, 1}, {8, 0, 1}, {4, 0, 1}});
  ASSERT_EQ(values.size(), 3u);
  EXPECT_NEAR(values[0], 10.0, 1e-9);
  EXPECT_NEAR(values[1], 50.0, 1e-9);
  EXPECT_NEAR(values[2], 30.0, 1e-9);
}

TEST(RbfInterpolatorTest, MergesCoincidentSensorsByAveraging) {
  auto samples = Sample(kTunnel, Curved);
  samples.push_back({kTunnel[7], samples[7].value + 10.0});
  samples.push_back({{kTunnel[9].x, kTunnel[9].y + 4e-4, kTunnel[9].z}, samples[9].value - 6.0});
  auto rbf = RbfInterpolator::Create(samples);
  ASSERT_TRUE(rbf.ok());
  EXPECT_EQ(rbf->site_count(), kTunnel.size());
  auto values = rbf->Evaluate(std::vector<Vec3>{kTunnel[7], {kTunnel[9].x, kTunnel[9].y + 2e-4, kTunnel[9].z}});
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], Curved(kTunnel[7]) + 5.0, 1e-9);
  EXPECT_NEAR((*values)[1], Curved(kTunnel[9]) - 3.0, 1e-9);
}

TEST(RbfInterpolatorTest, ASensorJustOffThePlaneIsStillInterpolated) {
  std::vector<Vec3> near_plane = RandomPoints(40, 5, {0, 0, 0}, {100, 0, 7});
  near_plane[11].y = 5e-4;  // within the 1 mm tolerance: the y direction is still left out
  const auto samples = Sample(near_plane, Curved);
  auto rbf = RbfInterpolator::Create(samples);
  ASSERT_TRUE(rbf.ok());
  EXPECT_EQ(rbf->polynomial_terms(), 3);
  auto values = rbf->Evaluate(near_plane);
  ASSERT_TRUE(values.ok());
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_NEAR((*values)[i], samples[i].value, 1e-7);
}

TEST(RbfInterpolatorTest, ManySensorsStayExact) {
  const auto sensors = RandomPoints(600, 6, {0, -5, 0}, {800, 5, 7});
  const auto samples = Sample(sensors, Curved);
  const auto values = Eval(samples, sensors);
  ASSERT_EQ(values.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_NEAR(values[i], samples[i].value, 1e-7);
}

TEST(RbfInterpolatorTest, GrowsAtMostLinearlyFarFromTheSensors) {
  const auto samples = Sample(kTunnel, Curved);
  const Vec3 u{0.6, 0.48, 0.64};
  std::vector<Vec3> along;
  for (double t : {1e4, 1e5, 1e6}) along.push_back({50 + t * u.x, t * u.y, 3 + t * u.z});
  const auto v = Eval(samples, along);
  ASSERT_EQ(v.size(), 3u);
  const double slope5 = v[1] / 1e5, slope6 = v[2] / 1e6;
  EXPECT_NEAR(slope6, slope5, 0.01 * (std::abs(slope5) + 1.0));
  EXPECT_NEAR(v[0] / 1e4, slope5, 0.1 * (std::abs(slope5) + 1.0));
}

TEST(RbfInterpolatorTest, GridEvaluationMatchesPointEvaluation) {
  auto rbf = RbfInterpolator::Create(Sample(kTunnel, Curved));
  ASSERT_TRUE(rbf.ok());
  const GridSpec grid = GridSpec::Spanning({-5, -6, -1}, {105, 6, 8}, 23, 4, 7);
  auto field = rbf->Evaluate(grid);
  ASSERT_TRUE(field.ok());
  const std::vector<Vec3> corner{grid.Point(22, 3, 6), grid.Point(5, 1, 2)};
  auto at = rbf->Evaluate(corner);
  ASSERT_TRUE(at.ok());
  EXPECT_NEAR(field->values[grid.Index(22, 3, 6)], (*at)[0], 1e-5 * std::abs((*at)[0]));
  EXPECT_NEAR(field->values[grid.Index(5, 1, 2)], (*at)[1], 1e-5 * std::abs((*at)[1]));
}

TEST(RbfInterpolatorTest, RefusesTooManySensors) {
  const auto sensors = RandomPoints(static_cast<int>(RbfInterpolator::kMaxSites) + 1, 7, {0, -5, 0}, {2000, 5, 7});
  EXPECT_EQ(RbfInterpolator::Create(Sample(sensors, Curved)).status().code(), StatusCode::kResourceExhausted);
}

TEST(RbfInterpolatorTest, RefusesAnXScaleOutOfRange) {
  RbfOptions options;
  options.x_scale = -1;
  EXPECT_EQ(RbfInterpolator::Create(Sample(kTunnel, Curved), options).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ts::core
