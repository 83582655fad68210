#include "ts/core/field_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

namespace ts::core {
namespace {

// A 100 m tunnel, piles at x = 0, 50, 100 (z = 1, 5) reading 20 + x + 10 z degC, and one CO analyser
// at x = 50, z = 2 reading 300 ppm.
Experiment Sample() {
  Experiment e;
  e.info.name = "sample";
  e.info.tunnel = {100, 10, 6, "rectangular"};
  e.info.derivation["ambient_temperature_c"] = 20;
  for (double x : {0.0, 50.0, 100.0})
    for (double z : {1.0, 5.0}) {
      const auto v = static_cast<float>(20 + x + 10 * z);
      e.sensors.push_back({"T", SensorKind::kThermocouple, Quantity::kTemperature, {x, 0, z}, {{0, 60}, {v, v}}});
    }
  e.sensors.push_back({"CO", SensorKind::kGasAnalyser, Quantity::kCo, {50, 0, 2}, {{0, 60}, {300, 300}}});
  return e;
}

TEST(FieldModelTest, FieldNamesParseAndUnknownOnesAreRefused) {
  EXPECT_EQ(*ParseField("optical_density"), Field::kOpticalDensity);
  auto bad = ParseField("humidity");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("humidity"), std::string::npos);
}

TEST(FieldModelTest, TemperatureFollowsTheChosenMethod) {
  Experiment e = Sample();
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kTemperature};
  const Vec3 p[] = {{25, 0, 3}};
  EXPECT_NEAR((*model->At(30, f, p))[0][0], 20 + 25 + 30, 1e-9);
}

TEST(FieldModelTest, DerivedFieldsComeFromTheLocalTemperature) {
  Experiment e = Sample();
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kO2, Field::kExtinction, Field::kOpticalDensity, Field::kVisibility};
  const Vec3 p[] = {{90, 0, 3}};
  auto v = *model->At(30, f, p);
  const DerivedAir air = DeriveFromTemperature(20 + 90 + 30, DerivationParams{});
  EXPECT_NEAR(v[0][0], air.o2_pct, 1e-5);
  EXPECT_NEAR(v[1][0], air.extinction_per_m, 1e-6);
  EXPECT_NEAR(v[2][0], air.extinction_per_m / std::numbers::ln10, 1e-6);
  EXPECT_NEAR(v[3][0], LocalVisibility(air.extinction_per_m, 3, 30), 1e-5);
}

TEST(FieldModelTest, ASingleAnalyserCarriesTheDefaultSlopeThroughItsReading) {
  Experiment e = Sample();
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kCo};
  const Vec3 p[] = {{50, 0, 2}, {53, 0, 2}, {90, 0, 2}};
  auto v = *model->At(30, f, p);
  // One analyser at a steady temperature determines only the intercept: the slope stays the
  // default's, 1.381 ppm/K, through its 300 ppm.
  const double slope = DefaultCorrelation(MeasuredQuantity::kCo, DerivationParams{}).slope;
  EXPECT_NEAR(v[0][0], 300, 1e-3);
  EXPECT_NEAR(v[0][1], 300 + 3 * slope, 1e-3);
  EXPECT_NEAR(v[0][2], 300 + 40 * slope, 1e-3);
}

TEST(FieldModelTest, GridValuesMatchPointValues) {
  Experiment e = Sample();
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kCo, Field::kTemperature};
  const GridSpec grid = GridSpec::Spanning({0, -5, 0}, {100, 5, 6}, 11, 3, 4);
  auto g = *model->OnGrid(30, f, grid, /*with_nearest_sensor=*/true);
  const Vec3 p[] = {grid.Point(5, 1, 2)};
  auto v = *model->At(30, f, p);
  EXPECT_NEAR(g.fields[0].values[grid.Index(5, 1, 2)], v[0][0], 1e-3);
  EXPECT_NEAR(g.fields[1].values[grid.Index(5, 1, 2)], v[1][0], 1e-3);
  EXPECT_NEAR(g.nearest_sensor_m.values[grid.Index(0, 1, 0)], 1.0, 1e-5);
}

TEST(FieldModelTest, NoLiveTemperatureSensorIsAnError) {
  Experiment e = Sample();
  for (auto& s : e.sensors) s.series.values.assign(s.series.values.size(), NAN);
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kTemperature};
  const Vec3 p[] = {{1, 0, 1}};
  EXPECT_FALSE(model->At(30, f, p).ok());
}

TEST(FieldModelTest, ConditionsForTheDoseAreAmbientWhenNothingIsKnown) {
  Experiment e = Sample();
  for (auto& s : e.sensors) s.series.values.assign(s.series.values.size(), NAN);
  auto model = FieldModel::Create(e);
  const Conditions c = model->ConditionsAt(30, {1, 0, 1});
  EXPECT_DOUBLE_EQ(c.temperature_c, 20);
  EXPECT_DOUBLE_EQ(c.visibility_m, 30);
}

TEST(FieldModelTest, BadDerivationTableIsRefused) {
  Experiment e = Sample();
  e.info.derivation["warp_factor"] = 9;
  EXPECT_FALSE(FieldModel::Create(e).ok());
}

TEST(FieldModelTest, AtEachGivesTheSameNumbersAsAtPointByPoint) {
  Experiment e = Sample();
  // Irregular times, a dropout and sensors on different clocks, so that pairs span several intervals.
  e.sensors[0].series = {{0, 7, 20, 60}, {20, 80, NAN, 200}};
  e.sensors[3].series = {{5, 33}, {100, 400}};
  e.sensors.back().series = {{0, 12, 60}, {0, 900, 100}};
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kTemperature, Field::kCo, Field::kVisibility, Field::kO2};
  std::vector<double> times;
  std::vector<Vec3> points;
  for (int i = 0; i < 40; ++i) {
    times.push_back(-5.0 + 2.0 * i);  // from before the record to after it
    points.push_back({2.5 * i, 0.1 * i - 2, 0.5 + 0.1 * i});
  }
  auto each = model->AtEach(times, f, points);
  ASSERT_TRUE(each.ok()) << each.status().ToString();
  for (std::size_t i = 0; i < times.size(); ++i) {
    auto one = model->At(times[i], f, std::span<const Vec3>(&points[i], 1));
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_NEAR((*each)[k][i], (*one)[k][0], 1e-3 * std::max(1.0, std::abs((*one)[k][0]))) << i << " field " << k;
  }
}

// Sample() on 100 irregular sample times, with a dropout, a smoke meter and a walk over them all.
struct LongWalk {
  Experiment experiment;
  std::vector<double> times;
  std::vector<Vec3> points;
};
LongWalk MakeLongWalk() {
  LongWalk w{Sample(), {}, {}};
  w.experiment.sensors.push_back({"OD", SensorKind::kSmokeMeter, Quantity::kOpticalDensity, {70, 0, 3}, {}});
  for (auto& s : w.experiment.sensors) {
    s.series = {};
    for (int k = 0; k < 100; ++k) {
      s.series.times_s.push_back(k * 1.5 + 0.01 * (k % 7));
      s.series.values.push_back(static_cast<float>(20 + s.position.x + 3 * k + 10 * s.position.z));
    }
  }
  w.experiment.sensors[1].series.values[40] = NAN;
  for (int i = 0; i < 400; ++i) {
    w.times.push_back(-3.0 + 0.4 * i);
    w.points.push_back({0.25 * i, 0.01 * i - 2, 0.5 + 0.01 * i});
  }
  return w;
}

constexpr Field kWalkFields[] = {Field::kTemperature, Field::kCo, Field::kVisibility, Field::kO2, Field::kExtinction};

PointValues WalkWith(const LongWalk& w, std::size_t knot_cache_bytes, InterpolationMethod method) {
  FieldModelOptions o;
  o.method = method;
  o.knot_cache_bytes = knot_cache_bytes;
  auto model = FieldModel::Create(w.experiment, o);
  auto first = model->AtEach(w.times, kWalkFields, w.points);
  auto again = model->AtEach(w.times, kWalkFields, w.points);  // from the knots kept by the first
  EXPECT_TRUE(first.ok() && again.ok());
  EXPECT_EQ(*first, *again);
  return *again;
}

TEST(FieldModelTest, KeptKnotsGiveTheSameNumbersAsPreparingEachAfresh) {
  const LongWalk w = MakeLongWalk();
  for (InterpolationMethod method : {InterpolationMethod::kPile, InterpolationMethod::kIdw}) {
    const PointValues fresh = WalkWith(w, 0, method);
    EXPECT_EQ(WalkWith(w, FieldModelOptions{}.knot_cache_bytes, method), fresh);
    EXPECT_EQ(WalkWith(w, 1, method), fresh);  // a cache too small for the walk: knots share slots
  }
}

TEST(FieldModelTest, ConcurrentWalksAgreeWithOneAlone) {
  const LongWalk w = MakeLongWalk();
  const PointValues alone = WalkWith(w, 0, InterpolationMethod::kPile);
  FieldModelOptions o;
  o.knot_cache_bytes = 1;  // few slots: threads replace each other's knots
  auto model = FieldModel::Create(w.experiment, o);
  std::vector<PointValues> seen(4);
  std::vector<std::thread> threads;
  for (auto& out : seen)
    threads.emplace_back([&] {
      for (int r = 0; r < 5; ++r) out = *model->AtEach(w.times, kWalkFields, w.points);
    });
  for (auto& t : threads) t.join();
  for (const auto& out : seen) EXPECT_EQ(out, alone);
}

TEST(FieldModelTest, GridComputesTheSensorDistanceOnlyWhenAsked) {
  Experiment e = Sample();
  auto model = FieldModel::Create(e);
  const Field f[] = {Field::kTemperature};
  auto g = model->OnGrid(30, f, GridSpec::Spanning({0, -5, 0}, {100, 5, 6}, 5, 2, 2));
  ASSERT_TRUE(g.ok());
  EXPECT_TRUE(g->nearest_sensor_m.values.empty());
  EXPECT_EQ(g->fields[0].values.size(), 20u);
}

}  // namespace
}  // namespace ts::core
