#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stability_support.h"
#include "ts/core/field_model.h"

namespace ts::core {
namespace {

using stability::Thermocouple;

constexpr Field kAll[] = {Field::kTemperature, Field::kOpticalDensity, Field::kExtinction, Field::kVisibility,
                          Field::kO2, Field::kCo, Field::kCo2};
const Vec3 kProbe[] = {{0, 0, 0}, {10, -4, 6}, {57.3, 1, 2}, {199.9, 3.9, 0.1}};

FieldModelOptions Using(InterpolationMethod method) {
  FieldModelOptions options;
  options.method = method;
  return options;
}

Experiment With(std::vector<Sensor> sensors) {
  Experiment e = stability::Tunnel();
  e.sensors = std::move(sensors);
  return e;
}

void ExpectAllFinite(const Experiment& e, InterpolationMethod method, double t = 30) {
  auto model = FieldModel::Create(e, Using(method));
  ASSERT_TRUE(model.ok());
  auto v = model->At(t, kAll, kProbe);
  ASSERT_TRUE(v.ok()) << v.status().ToString();
  for (const auto& field : *v)
    for (double x : field) EXPECT_TRUE(std::isfinite(x)) << InterpolationMethodName(method);
}

TEST(FieldStabilityTest, CoincidentSensors) {
  auto e = With({Thermocouple({50, 0, 3}, {0, 60}, {100, 100}), Thermocouple({50, 0, 3}, {0, 60}, {300, 300}),
                 Thermocouple({60, 0, 1}, {0, 60}, {20, 20})});
  for (auto m : kInterpolationMethods) ExpectAllFinite(e, m);
}

TEST(FieldStabilityTest, CollinearSensors) {
  auto e = With({Thermocouple({10, 0, 3}, {0, 60}, {30, 30}), Thermocouple({20, 0, 3}, {0, 60}, {60, 60}),
                 Thermocouple({30, 0, 3}, {0, 60}, {90, 90})});
  for (auto m : kInterpolationMethods) ExpectAllFinite(e, m);
}

TEST(FieldStabilityTest, CoplanarSensors) {
  auto e = With({Thermocouple({10, 0, 1}, {0, 60}, {30, 30}), Thermocouple({20, 0, 3}, {0, 60}, {60, 60}),
                 Thermocouple({30, 0, 5}, {0, 60}, {90, 90}), Thermocouple({40, 0, 2}, {0, 60}, {50, 50})});
  for (auto m : kInterpolationMethods) ExpectAllFinite(e, m);
}

TEST(FieldStabilityTest, ASingleSensorGivesAConstantField) {
  auto e = With({Thermocouple({50, 0, 3}, {0, 60}, {120, 120})});
  for (auto m : kInterpolationMethods) {
    auto model = FieldModel::Create(e, Using(m));
    const Field t[] = {Field::kTemperature};
    auto v = model->At(30, t, kProbe);
    ASSERT_TRUE(v.ok());
    for (double x : (*v)[0]) EXPECT_NEAR(x, 120, 1e-4) << InterpolationMethodName(m);
  }
}

TEST(FieldStabilityTest, AllSamplesMissingAtAnInstantIsAClearError) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto e = With({Thermocouple({50, 0, 3}, {0, 60}, {nan, nan}), Thermocouple({60, 0, 3}, {0, 60}, {nan, nan})});
  for (auto m : kInterpolationMethods) {
    auto model = FieldModel::Create(e, Using(m));
    auto v = model->At(30, kAll, kProbe);
    ASSERT_FALSE(v.ok()) << InterpolationMethodName(m);
    EXPECT_NE(v.status().message().find("no live sensors"), std::string::npos) << v.status().message();
    auto grid = model->OnGrid(30, kAll, GridSpec::Spanning({0, -4, 0}, {200, 4, 6}, 5, 3, 3));
    EXPECT_FALSE(grid.ok()) << InterpolationMethodName(m);
  }
}

TEST(FieldStabilityTest, GapsInTimeKeepEveryMethodFiniteAcrossAFrameLoop) {
  // One frame loop, back and forth in time over a sensor's missing samples, with the work the
  // model keeps across frames (delaunay's triangulation).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto e = With({Thermocouple({50, 0, 3}, {0, 10, 20, 30}, {100, nan, nan, 120}),
                 Thermocouple({60, 0, 1}, {0, 30}, {20, 25}), Thermocouple({60, 0, 5}, {0, 30}, {300, 310}),
                 Thermocouple({90, 2, 3}, {0, 30}, {40, 45})});
  const GridSpec grid = GridSpec::Spanning({0, -4, 0}, {200, 4, 6}, 21, 5, 7);
  for (auto m : kInterpolationMethods) {
    auto model = FieldModel::Create(e, Using(m));
    GridValues frame;
    for (double t : {0.0, 10.0, 20.0, 30.0, 10.0, 0.0}) {
      ASSERT_TRUE(model->OnGridInto(t, kAll, grid, true, frame).ok()) << InterpolationMethodName(m);
      for (const auto& f : frame.fields)
        for (float v : f.values) ASSERT_TRUE(std::isfinite(v)) << InterpolationMethodName(m) << " t " << t;
    }
  }
}

TEST(FieldStabilityTest, NegativeAndNaNSensorValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto e = With({Thermocouple({50, 0, 3}, {0, 60}, {-40, nan}), Thermocouple({60, 0, 3}, {0, 60}, {nan, -10}),
                 Thermocouple({70, 0, 1}, {0, 60}, {20, 25})});
  for (auto m : kInterpolationMethods) ExpectAllFinite(e, m);
}

TEST(FieldStabilityTest, TimesNotAlignedAcrossSensors) {
  auto e = With({Thermocouple({50, 0, 3}, {0, 7, 31}, {20, 200, 400}), Thermocouple({60, 0, 3}, {3, 30}, {20, 300}),
                 Thermocouple({70, 0, 1}, {1.5, 2.5, 90}, {20, 21, 22})});
  for (auto m : kInterpolationMethods)
    for (double t : {0.0, 2.0, 7.0, 29.99, 1000.0}) ExpectAllFinite(e, m, t);
}

TEST(FieldStabilityTest, TemperaturesAtTheExtremesDeriveFiniteAir) {
  auto e = With({Thermocouple({50, 0, 3}, {0, 60}, {1400, 1400}), Thermocouple({60, 0, 3}, {0, 60}, {-30, -30})});
  for (auto m : kInterpolationMethods) ExpectAllFinite(e, m);
}

TEST(FieldStabilityTest, ANonFiniteTimeIsRefused) {
  auto e = stability::Tunnel();
  auto model = FieldModel::Create(e);
  EXPECT_FALSE(model->At(std::numeric_limits<double>::quiet_NaN(), kAll, kProbe).ok());
  EXPECT_FALSE(model->At(std::numeric_limits<double>::infinity(), kAll, kProbe).ok());
}

}  // namespace
}  // namespace ts::core

namespace ts::core {
namespace {

// Measured quantities under hard cases (docs/science.md, "Measured quantities"): every field and
// every error estimate stays finite, and a live analyser still reads its own measurement.

constexpr Field kWithErrors[] = {Field::kTemperature,      Field::kO2,         Field::kCo,
                                 Field::kCo2,              Field::kVisibility, Field::kOpticalDensity,
                                 Field::kTemperatureError, Field::kO2Error,    Field::kCoError,
                                 Field::kCo2Error,         Field::kVisibilityError};

Sensor Analyser(Quantity q, Vec3 at, std::vector<double> times, std::vector<float> values) {
  return {"GA", SensorKind::kGasAnalyser, q, at, {std::move(times), std::move(values)}};
}

void ExpectFiniteEverywhere(const Experiment& e, double t = 300) {
  for (auto m : kInterpolationMethods) {
    auto model = FieldModel::Create(e, Using(m));
    ASSERT_TRUE(model.ok()) << model.status().ToString();
    auto v = model->At(t, kWithErrors, kProbe);
    ASSERT_TRUE(v.ok()) << v.status().ToString();
    for (const auto& field : *v)
      for (double x : field) EXPECT_TRUE(std::isfinite(x)) << InterpolationMethodName(m);
    const GridSpec grid = GridSpec::Spanning({0, -4, 0}, {200, 4, 6}, 9, 3, 4);
    auto g = model->OnGrid(t, kWithErrors, grid);
    ASSERT_TRUE(g.ok()) << g.status().ToString();
    for (const auto& field : g->fields)
      for (float x : field.values) EXPECT_TRUE(std::isfinite(x)) << InterpolationMethodName(m);
  }
}

TEST(MeasuredStabilityTest, NaNAndInfinityInAnAnalysersReadings) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  auto e = stability::Tunnel();
  e.sensors.push_back(Analyser(Quantity::kCo, {50, 0, 2}, {0, 200, 400, 600}, {nan, 800, inf, -inf}));
  e.sensors.push_back(Analyser(Quantity::kCo, {150, 0, 2}, {0, 600}, {100, 300}));
  e.sensors.push_back(Analyser(Quantity::kO2, {100, 0, 4}, {0, 600}, {nan, nan}));
  ExpectFiniteEverywhere(e);
}

TEST(MeasuredStabilityTest, AnalysersOutsideTheThermocouplesSpan) {
  auto e = stability::Tunnel();
  e.info.tunnel.length_m = 400;
  for (double x : {250.0, 320.0, 399.0})
    e.sensors.push_back(Analyser(Quantity::kCo2, {x, 0, 3}, {0, 600}, {1.5f, 2.5f}));
  ExpectFiniteEverywhere(e);
  auto model = FieldModel::Create(e);
  const Field co2[] = {Field::kCo2};
  const Vec3 at[] = {{320, 0, 3}};
  EXPECT_NEAR((*model->At(300, co2, at))[0][0], 2.0, 1e-4);
}

TEST(MeasuredStabilityTest, ARiseOfZeroEverywhere) {
  auto e = stability::Tunnel(20.0f);  // every thermocouple at ambient
  for (double x : {25.0, 75.0, 125.0})
    e.sensors.push_back(Analyser(Quantity::kCo, {x, 0, 3}, {0, 600}, {static_cast<float>(x), static_cast<float>(x)}));
  ExpectFiniteEverywhere(e);
}

TEST(MeasuredStabilityTest, ANegativeFitIsClampedAndTheAnalysersStillRead) {
  // CO lowest where it is hottest: an unphysical slope, clamped to zero.
  auto e = stability::Tunnel();
  e.sensors.push_back(Analyser(Quantity::kCo, {50, 0, 0.5}, {0, 600}, {900, 900}));
  e.sensors.push_back(Analyser(Quantity::kCo, {50, 0, 5.5}, {0, 600}, {100, 100}));
  e.sensors.push_back(Analyser(Quantity::kCo, {150, 0, 3}, {0, 600}, {500, 500}));
  ExpectFiniteEverywhere(e);
  auto model = FieldModel::Create(e);
  EXPECT_TRUE(model->calibration()[static_cast<std::size_t>(MeasuredQuantity::kCo)].whole.slope_clamped);
  const Field co[] = {Field::kCo};
  const Vec3 at[] = {{50, 0, 0.5}, {50, 0, 5.5}};
  auto v = *model->At(300, co, at);
  EXPECT_NEAR(v[0][0], 900, 1e-2);
  EXPECT_NEAR(v[0][1], 100, 1e-2);
}

TEST(MeasuredStabilityTest, OneAnalyserAndHugeReadings) {
  auto e = stability::Tunnel(1300.0f);
  e.sensors.push_back(Analyser(Quantity::kCo, {100, 0, 3}, {0, 600}, {1e9f, 3e38f}));
  ExpectFiniteEverywhere(e, 0);
  ExpectFiniteEverywhere(e, 600);
}

}  // namespace
}  // namespace ts::core
