#include "ts/core/idw_interpolation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ts::core {
namespace {

// Sensors scattered through a 100 m x 10 m x 7 m box, with values from a smooth curved field.
std::vector<PointSample> Scattered(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0, 100), uy(-5, 5), uz(0, 7);
  std::vector<PointSample> out;
  for (int i = 0; i < n; ++i) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    out.push_back({p, 20 + 300 * std::exp(-0.002 * (p.x - 40) * (p.x - 40)) * p.z / 7 + 2 * p.y});
  }
  return out;
}

std::vector<Vec3> Queries(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-20, 120), uy(-8, 8), uz(-2, 9);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back({ux(rng), uy(rng), uz(rng)});
  return out;
}

double Distance(const Vec3& a, const Vec3& b, double x_scale = 1.0) {
  return std::hypot((a.x - b.x) * x_scale, a.y - b.y, a.z - b.z);
}

// Shepard's mean over the `k` nearest sensors (all when k == 0) within `radius` (0: no limit), or
// the nearest sensor's value when none is within the radius: computed the slow, obvious way.
double BruteForce(const std::vector<PointSample>& s, const Vec3& p, double power, std::size_t k,
                  double radius = 0) {
  std::vector<std::pair<double, double>> by_distance;
  for (const auto& x : s) by_distance.push_back({Distance(x.position, p), x.value});
  std::sort(by_distance.begin(), by_distance.end());
  if (k > 0) by_distance.resize(std::min(k, by_distance.size()));
  if (radius > 0) {
    const double nearest = by_distance.front().second;
    std::erase_if(by_distance, [radius](const auto& dv) { return dv.first > radius; });
    if (by_distance.empty()) return nearest;
  }
  double sw = 0, swv = 0;
  for (const auto& [d, v] : by_distance) {
    sw += std::pow(d, -power);
    swv += std::pow(d, -power) * v;
  }
  return swv / sw;
}

// Shepard's classic method: power 2, every sensor, Euclidean, plain values.
IdwOptions Classic() { return ClassicShepardOptions(); }

TEST(IdwInterpolatorTest, ReturnsEachSensorsValueAtItsPosition) {
  const auto samples = Scattered(40, 1);
  std::vector<Vec3> at;
  for (const auto& s : samples) at.push_back(s.position);
  for (int k : {0, 5}) {
    IdwOptions options;
    options.k_nearest = k;
    auto idw = IdwInterpolator::Create(samples, options);
    ASSERT_TRUE(idw.ok());
    auto values = idw->Evaluate(at);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_EQ((*values)[i], samples[i].value);
  }
}

TEST(IdwInterpolatorTest, MatchesShepardsFormulaForEachPower) {
  const auto samples = Scattered(30, 2);
  const auto points = Queries(100, 3);
  for (double power : {1.0, 2.0, 3.0, 4.0, 2.5}) {
    IdwOptions options = Classic();
    options.power = power;
    auto idw = IdwInterpolator::Create(samples, options);
    ASSERT_TRUE(idw.ok());
    auto values = idw->Evaluate(points);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = BruteForce(samples, points[i], power, 0);
      ASSERT_NEAR((*values)[i], expected, 1e-10 * std::abs(expected)) << "power " << power;
    }
  }
}

TEST(IdwInterpolatorTest, KNearestMatchesShepardsFormulaOverTheNearest) {
  const auto samples = Scattered(200, 4);
  const auto points = Queries(300, 5);
  for (int k : {1, 3, 12}) {
    IdwOptions options = Classic();
    options.k_nearest = k;
    auto idw = IdwInterpolator::Create(samples, options);
    ASSERT_TRUE(idw.ok());
    auto values = idw->Evaluate(points);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = BruteForce(samples, points[i], 2.0, static_cast<std::size_t>(k));
      ASSERT_NEAR((*values)[i], expected, 1e-9 * std::abs(expected)) << "k " << k << " point " << i;
    }
  }
}

TEST(IdwInterpolatorTest, RadiusWithAndWithoutKNearestMatchesShepardsFormula) {
  const auto samples = Scattered(150, 11);
  const auto points = Queries(300, 12);
  for (int k : {0, 4}) {
    IdwOptions options = Classic();
    options.k_nearest = k;
    options.radius_m = 12.0;
    auto values = IdwInterpolator::Create(samples, options)->Evaluate(points);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = BruteForce(samples, points[i], 2.0, static_cast<std::size_t>(k), 12.0);
      ASSERT_NEAR((*values)[i], expected, 1e-9 * std::abs(expected)) << "k " << k << " point " << i;
    }
  }
}

TEST(IdwInterpolatorTest, RadiusLeavesOutFarSensors) {
  std::vector<PointSample> samples{{{0, 0, 1}, 10.0}, {{10, 0, 1}, 30.0}, {{12, 0, 1}, 50.0}};
  IdwOptions options = Classic();
  options.radius_m = 5.0;
  auto idw = IdwInterpolator::Create(samples, options);
  ASSERT_TRUE(idw.ok());
  auto values = idw->Evaluate(std::vector<Vec3>{{1, 0, 1}, {11, 0, 1}, {-100, 0, 1}});
  ASSERT_TRUE(values.ok());
  EXPECT_EQ((*values)[0], 10.0);               // only the first sensor is within 5 m
  EXPECT_NEAR((*values)[1], 40.0, 1e-12);      // two at 1 m, equal weights
  EXPECT_EQ((*values)[2], 10.0);               // none within: the nearest
}

TEST(IdwInterpolatorTest, ReproducesAConstantFieldExactly) {
  auto samples = Scattered(50, 6);
  for (auto& s : samples) s.value = 0.1;
  const GridSpec grid = GridSpec::Spanning({-10, -6, -1}, {110, 6, 8}, 20, 5, 6);
  for (int k : {0, 4}) {
    IdwOptions options;
    options.k_nearest = k;
    auto field = IdwInterpolator::Create(samples, options)->Evaluate(grid);
    ASSERT_TRUE(field.ok());
    for (float v : field->values) ASSERT_EQ(v, 0.1f);
  }
}

TEST(IdwInterpolatorTest, NeverLeavesTheSampleRange) {
  const auto samples = Scattered(60, 7);
  const auto [lo, hi] = std::minmax_element(samples.begin(), samples.end(),
                                            [](const auto& a, const auto& b) { return a.value < b.value; });
  auto values = IdwInterpolator::Create(samples)->Evaluate(Queries(2000, 8));
  ASSERT_TRUE(values.ok());
  for (double v : *values) {
    ASSERT_GE(v, lo->value);
    ASSERT_LE(v, hi->value);
  }
}

TEST(IdwInterpolatorTest, TheClassicMethodTendsToTheMeanOfTheSensorsFarAway) {
  const auto samples = Scattered(25, 9);
  double mean = 0;
  for (const auto& s : samples) mean += s.value / static_cast<double>(samples.size());
  auto values = IdwInterpolator::Create(samples, Classic())->Evaluate(std::vector<Vec3>{{5e8, 0, 0}, {0, -5e8, 5e8}});
  ASSERT_TRUE(values.ok());
  EXPECT_NEAR((*values)[0], mean, 1e-5 * mean);
  EXPECT_NEAR((*values)[1], mean, 1e-5 * mean);
}

TEST(IdwInterpolatorTest, AnXScaleBelowOneFavoursSensorsAlongTheTunnel) {
  // From (0, 0, 0): sensor A is 10 m along the tunnel, sensor B 3 m up.
  std::vector<PointSample> samples{{{10, 0, 0}, 1.0}, {{0, 0, 3}, 0.0}};
  const std::vector<Vec3> at{{0, 0, 0}};
  IdwOptions scaled = Classic();
  scaled.x_scale = 0.1;  // A now counts as 1 m away
  auto plain = IdwInterpolator::Create(samples, Classic())->Evaluate(at);
  auto along = IdwInterpolator::Create(samples, scaled)->Evaluate(at);
  ASSERT_TRUE(plain.ok() && along.ok());
  EXPECT_NEAR((*plain)[0], (1.0 / 100) / (1.0 / 100 + 1.0 / 9), 1e-12);
  EXPECT_NEAR((*along)[0], 1.0 / (1.0 + 1.0 / 9), 1e-12);
}

TEST(IdwInterpolatorTest, AYScaleBelowOneFavoursSensorsAcrossTheTunnel) {
  // From (0, 0, 0): sensor A is 4 m across the tunnel, sensor B 2 m up.
  std::vector<PointSample> samples{{{0, 4, 0}, 1.0}, {{0, 0, 2}, 0.0}};
  IdwOptions scaled = Classic();
  scaled.y_scale = 0.25;  // A now counts as 1 m away
  auto across = IdwInterpolator::Create(samples, scaled)->Evaluate(std::vector<Vec3>{{0, 0, 0}});
  ASSERT_TRUE(across.ok());
  EXPECT_NEAR((*across)[0], 1.0 / (1.0 + 1.0 / 4), 1e-12);
}

// Two piles of sensors, 20 m apart, with a field that depends on height alone.
std::vector<PointSample> PilesLinearInHeight() {
  std::vector<PointSample> out;
  for (double x : {0.0, 20.0})
    for (double z : {0.5, 1.5, 3.0, 4.5, 6.0}) out.push_back({{x, 0, z}, 30 + 40 * z});
  return out;
}

TEST(IdwInterpolatorTest, NodalGradientsReproduceAFieldLinearInHeight) {
  auto idw = IdwInterpolator::Create(PilesLinearInHeight());
  ASSERT_TRUE(idw.ok());
  const std::vector<Vec3> between{{7, 0.5, 0.9}, {13, -2, 2.2}, {19, 1, 5.99}, {0.5, 0, 4.1}};
  auto values = idw->Evaluate(between);
  ASSERT_TRUE(values.ok());
  for (std::size_t i = 0; i < between.size(); ++i) EXPECT_NEAR((*values)[i], 30 + 40 * between[i].z, 1e-9);
  // Without them the profile between two sensor heights is a blend of plateaus, not the line.
  IdwOptions flat;
  flat.vertical_gradients = false;
  auto stepped = IdwInterpolator::Create(PilesLinearInHeight(), flat)->Evaluate(between);
  EXPECT_GT(std::abs((*stepped)[0] - (30 + 40 * 0.9)), 1.0);
}

TEST(IdwInterpolatorTest, NodalValuesAreClampedToTheSensorsUsed) {
  // Above the top sensor the nodal functions would keep rising; the field stops at the top value.
  auto values = IdwInterpolator::Create(PilesLinearInHeight())->Evaluate(std::vector<Vec3>{{10, 0, 50}, {10, 0, -50}});
  ASSERT_TRUE(values.ok());
  EXPECT_DOUBLE_EQ((*values)[0], 30 + 40 * 6.0);
  EXPECT_DOUBLE_EQ((*values)[1], 30 + 40 * 0.5);
}

TEST(IdwInterpolatorTest, BalancedNeighboursComeFromBothSidesAlongTheTunnel) {
  // Beside a station at x = 1..3 with the previous one 10 m upstream: the two nearest are both
  // downstream, the balanced two one from each side.
  std::vector<PointSample> samples{{{-10, 0, 1}, 0.0}, {{1, 0, 1}, 100.0}, {{2, 0, 1}, 100.0}, {{3, 0, 1}, 100.0}};
  IdwOptions options = Classic();
  options.k_nearest = 2;
  options.power = 1;
  auto nearest = IdwInterpolator::Create(samples, options)->Evaluate(std::vector<Vec3>{{0, 0, 1}});
  options.balance_along_x = true;
  auto balanced = IdwInterpolator::Create(samples, options)->Evaluate(std::vector<Vec3>{{0, 0, 1}});
  ASSERT_TRUE(nearest.ok() && balanced.ok());
  EXPECT_DOUBLE_EQ((*nearest)[0], 100.0);
  EXPECT_NEAR((*balanced)[0], 100.0 * 10 / 11, 1e-12);  // weights 1/10 and 1/1: linear between them
  // Beyond the last station nothing lies downstream: the upstream side makes up the k.
  auto beyond = IdwInterpolator::Create(samples, options)->Evaluate(std::vector<Vec3>{{5, 0, 1}});
  EXPECT_DOUBLE_EQ((*beyond)[0], 100.0);
}

TEST(IdwInterpolatorTest, BalancedKNearestMatchesABruteForceSelection) {
  const auto samples = Scattered(120, 13);
  const auto points = Queries(300, 14);
  IdwOptions options = Classic();
  options.k_nearest = 6;
  options.balance_along_x = true;
  auto values = IdwInterpolator::Create(samples, options)->Evaluate(points);
  ASSERT_TRUE(values.ok());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::pair<double, double>> up, down;
    for (const auto& s : samples)
      (s.position.x <= points[i].x ? up : down).push_back({Distance(s.position, points[i]), s.value});
    std::sort(up.begin(), up.end());
    std::sort(down.begin(), down.end());
    std::size_t take_up = std::min<std::size_t>(up.size(), 3);
    const std::size_t take_down = std::min(down.size(), 6 - take_up);
    take_up = std::min(up.size(), 6 - take_down);
    double sw = 0, swv = 0;
    for (std::size_t k = 0; k < take_up; ++k) sw += 1 / (up[k].first * up[k].first), swv += up[k].second / (up[k].first * up[k].first);
    for (std::size_t k = 0; k < take_down; ++k)
      sw += 1 / (down[k].first * down[k].first), swv += down[k].second / (down[k].first * down[k].first);
    ASSERT_NEAR((*values)[i], swv / sw, 1e-9 * std::abs(swv / sw)) << i;
  }
}

TEST(IdwInterpolatorTest, MergesCoincidentSensors) {
  std::vector<PointSample> samples{{{1, 0, 1}, 10.0}, {{1, 0, 1.0005}, 20.0}, {{5, 0, 1}, 0.0}};
  auto idw = IdwInterpolator::Create(samples);
  ASSERT_TRUE(idw.ok());
  EXPECT_EQ(idw->site_count(), 2u);
  EXPECT_NEAR((*idw->Evaluate(std::vector<Vec3>{{1, 0, 1.00025}}))[0], 15.0, 1e-12);
}

TEST(IdwInterpolatorTest, RefusesOptionsOutOfRange) {
  const auto samples = Scattered(5, 10);
  auto refused = [&](auto mutate) {
    IdwOptions o;
    mutate(o);
    return IdwInterpolator::Create(samples, o).status().code() == StatusCode::kInvalidArgument;
  };
  EXPECT_TRUE(refused([](IdwOptions& o) { o.power = 0; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.power = 17; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.power = std::nan(""); }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.k_nearest = -1; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.radius_m = -1; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.x_scale = 0; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.x_scale = 1e4; }));
  EXPECT_FALSE(refused([](IdwOptions& o) { o.x_scale = 0.01; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.y_scale = 0; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.y_scale = 1e4; }));
  EXPECT_TRUE(refused([](IdwOptions& o) { o.gradient_neighbours = 0; }));
}

}  // namespace
}  // namespace ts::core
