// The analyses' pure parts on cases with closed-form answers: a front moving at a constant speed,
// curves shifted or scaled by known amounts, and the scale mapping between two experiments.
#include "ts/core/analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ts::core {
namespace {

// A field linear in x and t about a front at |x - fire| = speed * t: level exactly on the front,
// higher inside it, on a 1 m line 0 .. 100 m and times 0 .. 20 s.
FrontLine SpreadingFront(double fire_x, double speed, double level) {
  FrontLine line;
  for (int i = 0; i <= 100; ++i) line.x_m.push_back(i);
  for (int t = 0; t <= 20; ++t) line.times_s.push_back(t);
  for (double t : line.times_s)
    for (double x : line.x_m)
      line.values.push_back(static_cast<float>(level + 2.0 * (speed * t - std::abs(x - fire_x))));
  return line;
}

TEST(FindFrontTest, AConstantSpeedFrontIsFoundOnBothSidesAtItsSpeed) {
  const FrontAnswer f = FindFront(SpreadingFront(50, 1.5, 60), 60, false, 50, true);
  ASSERT_EQ(f.fronts.size(), 21u);
  EXPECT_NEAR(*f.fronts[10].downstream_x_m, 65.0, 1e-4);
  EXPECT_NEAR(*f.fronts[10].upstream_x_m, 35.0, 1e-4);
  EXPECT_NEAR(*f.downstream_speed_m_s, 1.5, 1e-5);
  EXPECT_NEAR(*f.upstream_speed_m_s, 1.5, 1e-5);
}

TEST(FindFrontTest, EachPointIsFirstReachedWhenTheFrontPasses) {
  const FrontAnswer f = FindFront(SpreadingFront(50, 1.5, 60), 60, false, 50, true);
  EXPECT_NEAR(*f.arrivals[65].time_s, 10.0, 1e-4);   // 15 m from the fire at 1.5 m/s
  EXPECT_NEAR(*f.arrivals[41].time_s, 6.0, 1e-4);    // 9 m upstream
  EXPECT_FALSE(f.arrivals[100].time_s.has_value());  // 50 m: beyond 30 m in 20 s
}

TEST(FindFrontTest, UpstreamIsTheMinusXSideWhenTheFlowRunsToMinusX) {
  const FrontAnswer f = FindFront(SpreadingFront(50, 1.0, 60), 60, false, 50, false);
  EXPECT_NEAR(*f.fronts[10].downstream_x_m, 40.0, 1e-4);
  EXPECT_NEAR(*f.fronts[10].upstream_x_m, 60.0, 1e-4);
}

TEST(FindFrontTest, AFallingFieldIsReachedBelowTheLevel) {
  FrontLine line = SpreadingFront(50, 1.0, 10);
  for (float& v : line.values) v = 20.0f - v;  // visibility: 10 m on the front, less inside it
  const FrontAnswer f = FindFront(line, 10, true, 50, true);
  EXPECT_NEAR(*f.fronts[8].downstream_x_m, 58.0, 1e-4);
}

TEST(FindFrontTest, AFrontAtThePortalStopsAtTheLineEnd) {
  const FrontAnswer f = FindFront(SpreadingFront(90, 2.0, 60), 60, false, 90, true);
  EXPECT_DOUBLE_EQ(*f.fronts[20].downstream_x_m, 100.0);
  EXPECT_NEAR(*f.fronts[20].upstream_x_m, 50.0, 1e-4);
}

TEST(FindFrontTest, NothingReachedGivesNoFrontAndNoSpeed) {
  const FrontAnswer f = FindFront(SpreadingFront(50, 1.0, 60), 1e6, false, 50, true);
  EXPECT_FALSE(f.fronts[5].downstream_x_m.has_value());
  EXPECT_FALSE(f.downstream_speed_m_s.has_value());
}

// A rise of `peak` above 20 peaking at `at_s`, sampled every second 0 .. 100 s.
std::vector<float> Pulse(double peak, double at_s, double base = 20) {
  std::vector<float> v;
  for (int t = 0; t <= 100; ++t) v.push_back(static_cast<float>(base + peak * std::exp(-std::pow((t - at_s) / 10, 2))));
  return v;
}

std::vector<double> Seconds() {
  std::vector<double> t;
  for (int i = 0; i <= 100; ++i) t.push_back(i);
  return t;
}

TEST(CompareCurvesTest, AShiftedCopyHasTheShiftAndNoPeakDifference) {
  auto c = CompareCurves(Seconds(), Pulse(300, 40), Pulse(300, 50), false);
  ASSERT_TRUE(c.ok());
  EXPECT_DOUBLE_EQ(c->peak_b_time_s - c->peak_a_time_s, 10.0);
  EXPECT_NEAR(*c->relative_difference, 0.0, 1e-6);
  EXPECT_GT(c->rms_difference, 50.0);
  EXPECT_EQ(c->samples, 101);
}

TEST(CompareCurvesTest, TheRelativeDifferenceIsOfTheRiseAboveTheBaseline) {
  auto c = CompareCurves(Seconds(), Pulse(300, 40), Pulse(360, 40), false);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(*c->relative_difference, 0.2, 1e-5);  // 360 / 300 - 1, the 20 C baseline left out
}

TEST(CompareCurvesTest, OxygensPeakIsItsMinimum) {
  auto c = CompareCurves(Seconds(), Pulse(-6, 30, 20.9), Pulse(-3, 30, 20.9), true);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->peak_a, 14.9, 1e-4);
  EXPECT_NEAR(*c->relative_difference, -0.5, 1e-5);
}

TEST(CompareCurvesTest, MissingSamplesAreLeftOutAndAFlatCurveHasNoRelativeDifference) {
  std::vector<float> a(101, 20.0f), b = Pulse(10, 50);
  a[3] = std::numeric_limits<float>::quiet_NaN();
  auto c = CompareCurves(Seconds(), a, b, false);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->samples, 100);
  EXPECT_FALSE(c->relative_difference.has_value());
}

TEST(CompareCurvesTest, NoCommonSampleIsAnError) {
  const std::vector<float> none(101, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(CompareCurves(Seconds(), Pulse(1, 1), none, false).ok());
}

TEST(SummarizeTest, TheBiasAndScatterAreOverThePeaks) {
  CurveComparison a, b;
  a.relative_difference = 0.1;
  b.relative_difference = -0.3;
  a.peak_b_time_s = 10;
  const CurveComparison both[] = {a, b};
  const ComparisonSummary s = Summarize(both);
  EXPECT_NEAR(s.mean_relative_difference, -0.1, 1e-12);
  EXPECT_NEAR(s.rms_relative_difference, std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(s.mean_time_shift_s, 5.0, 1e-12);
}

TEST(SummarizeTest, PlacesTheFireHardlyReachedAreLeftOutOfThePeaksStatistics) {
  CurveComparison reached, grazed;
  reached.peak_a = 300, reached.relative_difference = 0.1;
  grazed.peak_a = 1e-3, grazed.relative_difference = 1e4;  // a rise of 0.001 against 300
  const CurveComparison both[] = {reached, grazed};
  const ComparisonSummary s = Summarize(both);
  EXPECT_EQ(s.comparisons, 2);
  EXPECT_EQ(s.with_rise, 1);
  EXPECT_NEAR(s.mean_relative_difference, 0.1, 1e-12);
}

TEST(CompareCurvesTest, ARiseAtNumericalZeroHasNoRelativeDifference) {
  std::vector<float> a(101, 0.0f), b = Pulse(1, 50, 0);
  a[40] = 1e-30f;
  auto c = CompareCurves(Seconds(), a, b, false);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->relative_difference.has_value());
}

TEST(MappingBetweenTest, FroudeScalesAModelToFullScale) {
  Experiment model, full;
  model.info.scale = "model";
  model.info.scale_factor = 25;
  model.info.tunnel = {10, 0.4, 0.3};
  full.info.tunnel = {250, 10, 7.5};
  full.info.fire.ignition_s = 100;
  const ExperimentMapping m = MappingBetween(model, full, true, 0);
  EXPECT_DOUBLE_EQ(m.PositionInB({2, 0.1, 0.2}).x, 50);
  EXPECT_DOUBLE_EQ(m.TimeInB(12), 100 + 60);  // 12 s at 1:25 is 60 s full scale
}

TEST(MappingBetweenTest, WithoutFroudePositionsGoByTheirFractionOfEachTunnel) {
  Experiment a, b;
  a.info.tunnel = {100, 10, 5};
  b.info.tunnel = {200, 8, 10};
  const ExperimentMapping m = MappingBetween(a, b, false, 30);
  const Vec3 p = m.PositionInB({50, 5, 2.5});
  EXPECT_DOUBLE_EQ(p.x, 100);
  EXPECT_DOUBLE_EQ(p.y, 4);
  EXPECT_DOUBLE_EQ(p.z, 5);
  EXPECT_DOUBLE_EQ(m.TimeInB(40), 10);  // B moved 30 s later
}

TEST(AnalysisFieldTest, FedAndTheFieldsParseButErrorEstimatesDoNot) {
  EXPECT_TRUE(ParseAnalysisField("fed", "fields")->fed());
  EXPECT_TRUE(ParseAnalysisField("visibility", "fields")->falls());
  const auto error = ParseAnalysisField("temperature_error", "fields");
  ASSERT_FALSE(error.ok());
  EXPECT_EQ(error.status().field(), "fields");
}

}  // namespace
}  // namespace ts::core
