// The measured-quantity contract (docs/science.md, "Measured quantities"): at a live sensor the
// field is the measurement; between and beyond the sensors it is within 1 % of the truth for
// uniform, linear-along-x and proportional-to-the-rise fields; the correlation alone only where no
// sensor of the quantity is live, and labelled so. Cases of a 100 x 8 x 6 m tunnel with analysers
// every 20 m at four heights, as in issue 14.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "ts/core/dose.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"

namespace ts::core {
namespace {

using Truth = std::function<double(const Vec3&)>;
constexpr double kTimes[] = {0, 100, 700, 1000};
constexpr double kStations[] = {10, 30, 50, 70, 90};
constexpr double kHeights[] = {1.0, 2.0, 3.5, 5.0};

// A temperature field exact under the pile method: piecewise linear along x between thermocouple
// piles every 5 m (a peak at x = 40 m, between two analysers), linear in height.
double PeakRise(double x) { return 10 + 190 * std::max(0.0, 1 - std::abs(x - 40) / 25); }
double PeakTemperature(const Vec3& p) { return 20 + PeakRise(p.x) * (0.2 + 0.8 * p.z / 6); }
double UniformTemperature(const Vec3&) { return 75; }

Experiment Tunnel(const Truth& temperature) {
  Experiment e;
  e.info.name = "contract";
  e.info.tunnel = {100, 8, 6, "rectangular"};
  e.info.derivation["ambient_temperature_c"] = 20;
  std::vector<double> times(std::begin(kTimes), std::end(kTimes));
  for (double x = 0; x <= 100; x += 5)
    for (double z : {0.0, 6.0}) {
      const Vec3 p{x, 0, z};
      const auto v = static_cast<float>(temperature(p));
      e.sensors.push_back({"T", SensorKind::kThermocouple, Quantity::kTemperature, p,
                           {times, std::vector<float>(times.size(), v)}});
    }
  return e;
}

void AddAnalysers(Experiment& e, Quantity q, const Truth& truth) {
  std::vector<double> times(std::begin(kTimes), std::end(kTimes));
  const SensorKind kind = (q == Quantity::kOpticalDensity || q == Quantity::kExtinctionCoefficient)
                              ? SensorKind::kSmokeMeter
                              : SensorKind::kGasAnalyser;
  for (double x : kStations)
    for (double z : kHeights) {
      const Vec3 p{x, 0, z};
      const auto v = static_cast<float>(truth(p));
      e.sensors.push_back({"G", kind, q, p, {times, std::vector<float>(times.size(), v)}});
    }
}

// The first case: thermocouples at 75 degC, analysers reading CO 3,500 ppm, CO2 4.2 % and
// O2 16.1 % everywhere.
Experiment UniformGases() {
  Experiment e = Tunnel(UniformTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3&) { return 3500; });
  AddAnalysers(e, Quantity::kCo2, [](const Vec3&) { return 4.2; });
  AddAnalysers(e, Quantity::kO2, [](const Vec3&) { return 16.1; });
  return e;
}

// A person standing at `at` from t0 to t1.
std::vector<Waypoint> Standing(const Vec3& at, double t0, double t1) { return {{at, t0}, {at, t1}}; }

// Between and beyond the analysers: off-centre, between stations, beyond the end stations, low and
// high (within the thermocouples' heights).
std::vector<Vec3> Probes() {
  return {{40, 0, 1.6}, {50, 3, 2}, {20, -3.5, 4.5}, {0, 0, 0.5}, {100, 3, 5.5}, {61, 1, 3}, {84, -2, 1.2}};
}

double ValueAt(const FieldModel& m, Field f, const Vec3& p, double t = 300) {
  const Field fs[] = {f};
  const Vec3 ps[] = {p};
  return (*m.At(t, fs, ps))[0][0];
}

void ExpectWithinOnePercent(const FieldModel& m, Field f, const Truth& truth) {
  for (const Vec3& p : Probes()) {
    const double want = truth(p);
    EXPECT_NEAR(ValueAt(m, f, p), want, 0.01 * std::abs(want) + 1e-6) << "at (" << p.x << ", " << p.y << ", " << p.z << ")";
  }
}

TEST(MeasuredFieldsTest, AtALiveAnalyserTheFieldIsItsMeasurement) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 1000 + 7 * p.x + 40 * p.z * p.z; });
  auto m = *FieldModel::Create(e);
  for (double x : kStations)
    for (double z : kHeights) EXPECT_NEAR(ValueAt(m, Field::kCo, {x, 0, z}), 1000 + 7 * x + 40 * z * z, 0.05);
}

TEST(MeasuredFieldsTest, UniformGasesHoldBetweenAndBeyondTheAnalysers) {
  const Experiment e = UniformGases();
  auto m = *FieldModel::Create(e);
  ExpectWithinOnePercent(m, Field::kCo, [](const Vec3&) { return 3500; });
  ExpectWithinOnePercent(m, Field::kCo2, [](const Vec3&) { return 4.2; });
  ExpectWithinOnePercent(m, Field::kO2, [](const Vec3&) { return 16.1; });
}

TEST(MeasuredFieldsTest, UniformGasHoldsWhereTheTemperaturePeaksBetweenAnalysers) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3&) { return 3500; });
  auto m = *FieldModel::Create(e);
  ExpectWithinOnePercent(m, Field::kCo, [](const Vec3&) { return 3500; });
}

TEST(MeasuredFieldsTest, GasLinearAlongTheTunnelIsLinearBetweenAndBeyond) {
  Experiment e = Tunnel(PeakTemperature);
  const Truth co = [](const Vec3& p) { return 500 + 30 * p.x; };
  const Truth o2 = [](const Vec3& p) { return 20.9 - 0.04 * p.x; };
  AddAnalysers(e, Quantity::kCo, co);
  AddAnalysers(e, Quantity::kO2, o2);
  auto m = *FieldModel::Create(e);
  ExpectWithinOnePercent(m, Field::kCo, co);
  ExpectWithinOnePercent(m, Field::kO2, o2);
}

TEST(MeasuredFieldsTest, GasProportionalToTheRiseFollowsAPeakBetweenAnalysers) {
  Experiment e = Tunnel(PeakTemperature);
  // 25 ppm CO and 0.02 % O2 per kelvin: far from the defaults (1.38 ppm/K, 0.069 %/K).
  const Truth co = [](const Vec3& p) { return 25 * (PeakTemperature(p) - 20); };
  const Truth o2 = [](const Vec3& p) { return 20.95 - 0.02 * (PeakTemperature(p) - 20); };
  AddAnalysers(e, Quantity::kCo, co);
  AddAnalysers(e, Quantity::kO2, o2);
  auto m = *FieldModel::Create(e);
  ExpectWithinOnePercent(m, Field::kCo, co);
  ExpectWithinOnePercent(m, Field::kO2, o2);
  EXPECT_NEAR(ValueAt(m, Field::kCo, {40, 0, 5.5}), co({40, 0, 5.5}), 0.01 * co({40, 0, 5.5}));  // the peak
}

TEST(MeasuredFieldsTest, TheCalibrationReportsTheFittedSlope) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 25 * (PeakTemperature(p) - 20); });
  auto m = *FieldModel::Create(e);
  const QuantityCalibration& co = m.calibration()[static_cast<std::size_t>(MeasuredQuantity::kCo)];
  EXPECT_TRUE(co.has_sensors);
  EXPECT_TRUE(co.whole.slope_fitted);
  EXPECT_NEAR(co.whole.correlation.slope, 25, 0.01);
  EXPECT_NEAR(co.whole.rms_residual, 0, 0.05);
  EXPECT_NEAR(co.default_correlation.slope, 1.381, 0.001);  // physics.md 3.5: 138.1 ppm at 100 K
  const QuantityCalibration& o2 = m.calibration()[static_cast<std::size_t>(MeasuredQuantity::kO2)];
  EXPECT_FALSE(o2.has_sensors);
  EXPECT_FALSE(o2.whole.slope_fitted);
}

TEST(MeasuredFieldsTest, SmokeMetersSetOpticalDensityExtinctionAndVisibilityTogether) {
  Experiment e = Tunnel(UniformTemperature);
  AddAnalysers(e, Quantity::kOpticalDensity, [](const Vec3&) { return 0.1; });
  auto m = *FieldModel::Create(e);
  const double k = 0.1 * std::numbers::ln10;
  ExpectWithinOnePercent(m, Field::kOpticalDensity, [](const Vec3&) { return 0.1; });
  ExpectWithinOnePercent(m, Field::kExtinction, [k](const Vec3&) { return k; });
  ExpectWithinOnePercent(m, Field::kVisibility, [k](const Vec3&) { return 3 / k; });
}

TEST(MeasuredFieldsTest, ASightLineThroughUniformSmokeEndsWhereTheClosedFormSays) {
  Experiment e = Tunnel(UniformTemperature);
  AddAnalysers(e, Quantity::kOpticalDensity, [](const Vec3&) { return 0.1; });
  auto m = *FieldModel::Create(e);
  const double a = 10 * std::numbers::pi / 180;
  auto v = QueryVisibility(m, 300, {20, 0, 3}, {std::cos(a), std::sin(a), 0});
  ASSERT_TRUE(v.ok()) << v.status().message();
  EXPECT_NEAR(v->ray.distance_m, 3 / (0.1 * std::numbers::ln10), 0.01 * 13.03);  // 13.03 m, threshold
}

TEST(MeasuredFieldsTest, ADoseInUniformMeasuredGasesMatchesTheClosedForm) {
  const Experiment e = UniformGases();
  auto m = *FieldModel::Create(e);
  DoseQuery q;
  q.route = Standing({50, 0, 1.6}, 100, 700);
  auto d = QueryRouteDose(m, q);
  ASSERT_TRUE(d.ok()) << d.status().message();
  const DoseRates r = RatesPerMinute({3500, 4.2, 16.1, 75}, DoseOptions{});
  const double closed = 10 * std::max({r.gas, r.co2, r.heat});
  EXPECT_NEAR(d->dose.total.fed(), closed, 0.01 * closed);
  ASSERT_TRUE(d->dose.fed_1.has_value());
  EXPECT_NEAR(d->dose.fed_1->time_s, 100 + 600 / closed, 1.0);
}

TEST(MeasuredFieldsTest, SourcesSayMeasuredOrDerived) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 25 * (PeakTemperature(p) - 20); });
  auto m = *FieldModel::Create(e);
  EXPECT_EQ(m.SourceAt(300, Field::kTemperature), FieldSource::kInterpolated);
  EXPECT_EQ(m.SourceAt(300, Field::kCo), FieldSource::kMeasured);
  EXPECT_EQ(m.SourceAt(300, Field::kCo2), FieldSource::kDefaultCorrelation);
  EXPECT_EQ(m.SourceAt(300, Field::kVisibility), FieldSource::kDefaultCorrelation);
  EXPECT_EQ(FieldSourceName(FieldSource::kCalibratedCorrelation), "derived-calibrated");
}

TEST(MeasuredFieldsTest, AnalysersThatNeverReadLeaveTheDefaultDerivation) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3&) { return std::numeric_limits<double>::quiet_NaN(); });
  auto m = *FieldModel::Create(e);
  const Vec3 p{40, 0, 3};
  EXPECT_EQ(m.SourceAt(300, Field::kCo), FieldSource::kDefaultCorrelation);
  EXPECT_NEAR(ValueAt(m, Field::kCo, p), DeriveFromTemperature(PeakTemperature(p), DerivationParams{}).co_ppm, 1e-3);
}

TEST(MeasuredFieldsTest, WithoutSensorsOfAQuantityTheDefaultDerivationStands) {
  Experiment e = Tunnel(PeakTemperature);
  auto m = *FieldModel::Create(e);
  const Vec3 p{40, 0, 3};
  EXPECT_NEAR(ValueAt(m, Field::kCo, p), DeriveFromTemperature(PeakTemperature(p), DerivationParams{}).co_ppm, 1e-3);
}

TEST(MeasuredFieldsTest, PointsGridsAndWalksAgreeAtAKnot) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 300 + 9 * p.x + 5 * PeakRise(p.x); });
  auto m = *FieldModel::Create(e);
  const GridSpec grid = GridSpec::Spanning({0, -4, 0}, {100, 4, 6}, 21, 3, 4);
  const Field f[] = {Field::kCo};
  auto g = *m.OnGrid(100, f, grid);
  const Vec3 p = grid.Point(7, 2, 1);
  const double t[] = {100};
  const Vec3 ps[] = {p};
  EXPECT_NEAR(g.fields[0].values[grid.Index(7, 2, 1)], ValueAt(m, Field::kCo, p, 100), 0.05);
  EXPECT_NEAR((*m.AtEach(t, f, ps))[0][0], ValueAt(m, Field::kCo, p, 100), 0.05);
}

TEST(MeasuredFieldsTest, AVentilationChangeGetsAFitPerWindow) {
  Experiment e = Tunnel(PeakTemperature);
  // 10 ppm/K for the first 20 minutes, 40 ppm/K after: each window is calibrated on its own.
  std::vector<double> times;
  for (double t = 0; t <= 2400; t += 30) times.push_back(t);
  for (auto& s : e.sensors) s.series = {times, std::vector<float>(times.size(), s.series.values[0])};
  for (double x : kStations)
    for (double z : kHeights) {
      const Vec3 p{x, 0, z};
      Series series{times, {}};
      for (double t : times) series.values.push_back(static_cast<float>((t < 1200 ? 10 : 40) * (PeakTemperature(p) - 20)));
      e.sensors.push_back({"CO", SensorKind::kGasAnalyser, Quantity::kCo, p, series});
    }
  auto m = *FieldModel::Create(e);
  const QuantityCalibration& co = m.calibration()[static_cast<std::size_t>(MeasuredQuantity::kCo)];
  ASSERT_EQ(co.windows.size(), 8u);
  EXPECT_NEAR(co.At(300).correlation.slope, 10, 0.01);
  EXPECT_NEAR(co.At(2000).correlation.slope, 40, 0.01);
  const Truth late = [](const Vec3& p) { return 40 * (PeakTemperature(p) - 20); };
  EXPECT_NEAR(ValueAt(m, Field::kCo, {40, 0, 4}, 2000), late({40, 0, 4}), 0.01 * late({40, 0, 4}));
}

}  // namespace
}  // namespace ts::core

namespace ts::core {
namespace {

// Error estimates (docs/science.md, "Error estimates").

TEST(ErrorEstimateTest, ErrorFieldsAreNamedAfterTheirFields) {
  EXPECT_EQ(*ParseField("co_error"), Field::kCoError);
  EXPECT_EQ(FieldName(ErrorFieldOf(Field::kVisibility)), "visibility_error");
  EXPECT_EQ(EstimatedField(Field::kO2Error), Field::kO2);
  EXPECT_EQ(FieldUnit(Field::kCoError), "ppm");
  EXPECT_TRUE(IsErrorField(Field::kTemperatureError));
  EXPECT_FALSE(IsErrorField(Field::kCo2));
}

TEST(ErrorEstimateTest, AFieldTheAnalysersDetermineExactlyHasNoError) {
  Experiment e = Tunnel(UniformTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 500 + 30 * p.x; });
  auto m = *FieldModel::Create(e);
  for (const Vec3& p : Probes()) EXPECT_NEAR(ValueAt(m, Field::kCoError, p), 0, 1e-3);
  EXPECT_NEAR(ValueAt(m, Field::kTemperatureError, {40, 0, 3}), 0, 1e-6);
}

TEST(ErrorEstimateTest, TheErrorIsZeroAtAnAnalyserAndGrowsAwayFromIt) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 1000 + 0.5 * (p.x - 50) * (p.x - 50); });
  auto m = *FieldModel::Create(e);
  EXPECT_NEAR(ValueAt(m, Field::kCoError, {50, 0, 2}), 0, 1e-6);
  const double near = ValueAt(m, Field::kCoError, {48, 0, 2}), far = ValueAt(m, Field::kCoError, {40, 0, 2});
  EXPECT_GT(near, 0);
  EXPECT_GT(far, 3 * near);
}

TEST(ErrorEstimateTest, TheEstimateIsOfTheOrderOfTheTrueErrorBetweenStations) {
  // Curvature along x that no trend term captures: midway between stations the field errs; the
  // leave-one-out estimate should be neither blind to it nor wildly above it.
  Experiment e = Tunnel(UniformTemperature);
  const Truth co = [](const Vec3& p) { return 1000 + 0.5 * (p.x - 50) * (p.x - 50); };
  AddAnalysers(e, Quantity::kCo, co);
  auto m = *FieldModel::Create(e);
  for (double x : {20.0, 40.0, 60.0}) {
    const Vec3 p{x, 0, 2};
    const double actual = std::abs(ValueAt(m, Field::kCo, p) - co(p));
    const double estimate = ValueAt(m, Field::kCoError, p);
    EXPECT_GT(estimate, 0.3 * actual) << "x = " << x;
    EXPECT_LT(estimate, 10 * actual + 1) << "x = " << x;
  }
}

TEST(ErrorEstimateTest, ADerivedQuantityCarriesHalfItsRiseAndTheTemperatureError) {
  Experiment e = Tunnel(PeakTemperature);
  auto m = *FieldModel::Create(e);
  const Vec3 p{40, 0, 3};
  const double co = ValueAt(m, Field::kCo, p);
  const double slope = DefaultCorrelation(MeasuredQuantity::kCo, DerivationParams{}).slope;
  EXPECT_NEAR(ValueAt(m, Field::kCoError, p), 0.5 * co + slope * ValueAt(m, Field::kTemperatureError, p), 1e-3);
}

TEST(ErrorEstimateTest, GridsPointsAndWalksGiveTheSameEstimates) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 1000 + 0.5 * (p.x - 50) * (p.x - 50); });
  auto m = *FieldModel::Create(e);
  const GridSpec grid = GridSpec::Spanning({0, -4, 0}, {100, 4, 6}, 21, 3, 4);
  const Field f[] = {Field::kCoError, Field::kTemperatureError, Field::kVisibilityError};
  auto g = *m.OnGrid(100, f, grid);
  const Vec3 p = grid.Point(7, 2, 1);
  const double t[] = {100};
  const Vec3 ps[] = {p};
  auto walk = *m.AtEach(t, f, ps);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(g.fields[i].values[grid.Index(7, 2, 1)], ValueAt(m, f[i], p, 100), 1e-3);
    EXPECT_NEAR(walk[i][0], ValueAt(m, f[i], p, 100), 1e-3);
  }
}

TEST(ErrorEstimateTest, OneAnalyserGivesAFiniteFallbackEstimate) {
  Experiment e = Tunnel(PeakTemperature);
  e.sensors.push_back({"CO", SensorKind::kGasAnalyser, Quantity::kCo, {50, 0, 2}, {{0, 1000}, {600, 600}}});
  auto m = *FieldModel::Create(e);
  const double at_6m = ValueAt(m, Field::kCoError, {56, 0, 2});
  EXPECT_TRUE(std::isfinite(at_6m));
  EXPECT_NEAR(at_6m, 600, 1.0);  // 100 % of the reading one tunnel height (6 m) away
}

TEST(ErrorEstimateTest, AnExactCaseHasANarrowBand) {
  const Experiment e = UniformGases();
  auto m = *FieldModel::Create(e);
  DoseQuery q;
  q.route = Standing({50, 0, 1.6}, 100, 700);
  q.band = true;
  auto d = *QueryRouteDose(m, q);
  ASSERT_TRUE(d.band.has_value());
  EXPECT_NEAR(d.band->low.fed(), d.dose.total.fed(), 1e-3 * d.dose.total.fed());
  EXPECT_NEAR(d.band->high.fed(), d.dose.total.fed(), 1e-3 * d.dose.total.fed());
}

TEST(ErrorEstimateTest, TheBandHoldsTheExpectedDoseAndTheEarliestCrossingComesFirst) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 3000 + 0.5 * (p.x - 50) * (p.x - 50); });
  auto m = *FieldModel::Create(e);
  DoseQuery q;
  q.route = Standing({40, 0, 1.6}, 100, 900);
  q.band = true;
  auto d = *QueryRouteDose(m, q);
  ASSERT_TRUE(d.band && d.dose.fed_0_3 && d.band->earliest_fed_0_3);
  EXPECT_LT(d.band->low.fed(), d.dose.total.fed());
  EXPECT_GT(d.band->high.fed(), d.dose.total.fed());
  EXPECT_LE(d.band->earliest_fed_0_3->time_s, d.dose.fed_0_3->time_s);
  if (d.band->latest_fed_0_3) {
    EXPECT_GE(d.band->latest_fed_0_3->time_s, d.dose.fed_0_3->time_s);
  }
}

TEST(ErrorEstimateTest, EveryDepartureOfASweepWithABandMayReachTheLevelsEarlier) {
  Experiment e = Tunnel(PeakTemperature);
  AddAnalysers(e, Quantity::kCo, [](const Vec3& p) { return 3000 + 0.5 * (p.x - 50) * (p.x - 50); });
  auto m = *FieldModel::Create(e);
  DoseQuery q;
  q.route = {{{40, 0, 1.6}, std::nullopt}, {{90, 0, 1.6}, std::nullopt}};
  q.speed_m_s = 0.1;
  q.band = true;
  auto s = *QuerySweep(m, q, 0, 300, 50);
  EXPECT_TRUE(s.band);
  ASSERT_EQ(s.departures.size(), 7u);
  for (const Departure& d : s.departures) {
    ASSERT_TRUE(d.t_fed_0_3_s && d.earliest_t_fed_0_3_s);
    EXPECT_LE(*d.earliest_t_fed_0_3_s, *d.t_fed_0_3_s);
  }
}

}  // namespace
}  // namespace ts::core
