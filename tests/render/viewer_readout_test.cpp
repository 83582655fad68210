// The HUD's text without a server or GL (issue 14): the calibration lines of the info panel, the
// click readout with sources and "± error", the walk's dose band, the hatching legend, where a
// click's probe goes, and the dose request's band.
#include <gtest/gtest.h>

#include "calibration_text.h"
#include "readout_text.h"
#include "section_spec.h"
#include "walk.h"

namespace ts::viewer {
namespace {

client::QuantityCalibration Co(bool sensors, bool fitted, bool clamped) {
  client::QuantityCalibration c;
  c.quantity = "co";
  c.unit = "ppm";
  c.slope_unit = "ppm/K";
  c.has_sensors = sensors;
  c.default_fit.slope = 1.38;
  c.whole.slope = clamped ? 0 : 12.34;
  c.whole.slope_fitted = fitted;
  c.whole.slope_clamped = clamped;
  c.whole.samples = fitted ? 4000 : 3;
  c.whole.rms_residual = 85.2;
  return c;
}

TEST(CalibrationTextTest, OneShortLinePerQuantity) {
  EXPECT_EQ(CalibrationLine(Co(true, true, false)), "CO: calibrated 12.3 ppm/K (default 1.38), RMS residual 85.2 ppm");
  EXPECT_EQ(CalibrationLine(Co(true, true, true)),
            "CO: calibrated 0 ppm/K (default 1.38), clamped, RMS residual 85.2 ppm");
  EXPECT_EQ(CalibrationLine(Co(true, false, false)),
            "CO: default slope 1.38 ppm/K kept (too few samples: 3), RMS residual 85.2 ppm");
  client::QuantityCalibration o2 = Co(false, false, false);
  o2.quantity = "o2";
  EXPECT_EQ(CalibrationLine(o2), "O2: default constants (no analyser)");
  client::QuantityCalibration smoke = o2;
  smoke.quantity = "extinction";
  EXPECT_EQ(CalibrationLine(smoke), "extinction: default constants (no smoke meter)");
  client::ExperimentMetadata m;
  m.calibration = {o2, Co(true, true, false)};
  ASSERT_EQ(CalibrationLines(m).size(), 2u);
  EXPECT_EQ(CalibrationLines(m)[0], "O2: default constants (no analyser)");
}

TEST(CalibrationTextTest, ShortNumbersKeepThreeFigures) {
  EXPECT_EQ(ShortNumber(12.34), "12.3");
  EXPECT_EQ(ShortNumber(1.384), "1.38");
  EXPECT_EQ(ShortNumber(0.0025), "0.0025");
  EXPECT_EQ(ShortNumber(85), "85");
  EXPECT_EQ(ShortNumber(1250.4), "1250");
  EXPECT_EQ(ShortNumber(0), "0");
}

client::ProbeResult Probe() {
  client::ProbeResult p;
  p.fields = {{"temperature", "C", {312.4}, "interpolated"},
              {"temperature_error", "C", {6.25}, "interpolated"},
              {"co", "ppm", {480}, "measured"},
              {"co_error", "ppm", {120}, "measured"},
              {"o2", "%", {19.5}, "derived-default"}};
  return p;
}

TEST(ReadoutTextTest, ProbeLinesNameTheSourceAndTheErrorWhenAsked) {
  const auto plain = ProbeLines(Probe(), false);
  ASSERT_EQ(plain.size(), 3u);
  EXPECT_EQ(plain[0], "temperature 312 °C (interpolated)");
  EXPECT_EQ(plain[1], "CO 480 ppm (measured)");
  EXPECT_EQ(plain[2], "O2 19.5 % (derived (default constants))");
  const auto errors = ProbeLines(Probe(), true);
  EXPECT_EQ(errors[0], "temperature 312 °C ± 6.25 (interpolated)");
  EXPECT_EQ(errors[1], "CO 480 ppm ± 120 (measured)");
  EXPECT_EQ(errors[2], "O2 19.5 % (derived (default constants))");  // no estimate asked: none shown
}

TEST(ReadoutTextTest, ClickFieldsAddTheirErrorsInTheUncertaintyView) {
  EXPECT_EQ(ClickProbeFields(false), (std::vector<std::string>{"temperature", "visibility", "o2", "co", "co2"}));
  const auto with = ClickProbeFields(true);
  ASSERT_EQ(with.size(), 10u);
  EXPECT_EQ(with[1], "temperature_error");
  EXPECT_EQ(with[7], "co_error");
}

TEST(ReadoutTextTest, DoseLinesShowTheBandAndTheEarliestFed1) {
  DoseView d;
  d.waypoints = 12;
  d.totals = {0.42, 0.40, 0.01, 0.02, "gas"};
  EXPECT_EQ(DoseLines(d)[0], "walk FED 0.42, governing gas, 12 waypoints");
  EXPECT_EQ(DoseLines(d)[1], "  gas 0.40  CO2 0.01  heat 0.02");
  EXPECT_EQ(DoseLines(d)[2], "  FED 1.0: expected: not reached");
  client::DoseBand band;
  band.low.fed = 0.31;
  band.high.fed = 0.58;
  d.band = band;
  EXPECT_EQ(DoseLines(d)[0], "walk FED 0.42 (0.31-0.58), governing gas, 12 waypoints");
  EXPECT_EQ(DoseLines(d)[2], "  FED 1.0 not reached, even with the error estimates against");
  d.band->earliest_fed_1 = client::DoseCrossing{1234, {}};
  d.fed_1 = client::DoseCrossing{1300, {}};
  EXPECT_EQ(DoseLines(d)[2], "  FED 1.0 may be reached from t = 1234 s (expected 1300 s)");
}

TEST(ReadoutTextTest, HatchLegendSaysWhatTheStripesMean) {
  SectionOption co{2, 1.7, "co"};
  EXPECT_EQ(HatchLegend(ToCrossSection(co)), "");
  const render::CrossSectionSpec spec = ToCrossSection(co, UncertaintyOption{true, 0.1});
  ASSERT_TRUE(spec.hatching);
  EXPECT_EQ(spec.hatching->error_field, "co_error");
  EXPECT_FLOAT_EQ(spec.hatching->threshold, 200);  // 10 % of 0 .. 2000 ppm
  EXPECT_EQ(HatchLegend(spec), "hatched: estimated error > 200 ppm; grey: > 600 ppm");
  SectionOption o2{2, 1.7, "o2"};  // a reversed scale: the range's size counts
  EXPECT_FLOAT_EQ(ToCrossSection(o2, UncertaintyOption{true, 0.2}).hatching->threshold, 1.8f);
}

TEST(ReadoutTextTest, SectionFieldsAskForTheErrorEstimateOnlyInTheUncertaintyView) {
  EXPECT_TRUE(SectionFields(std::nullopt, UncertaintyOption{true, 0.1}).empty());
  SectionOption t{2, 1.7, "temperature"};
  EXPECT_EQ(SectionFields(t, {}), (std::vector<std::string>{"temperature"}));
  EXPECT_EQ(SectionFields(t, UncertaintyOption{true, 0.1}),
            (std::vector<std::string>{"temperature", "temperature_error"}));
}

TEST(ReadoutTextTest, ClickProbeHitsTheSectionElseStopsShortOfTheSightLineEnd) {
  const std::array<double, 3> from{10, 0, 1.7}, direction{2, 0, 0}, end{40, 0, 1.7};
  const auto at_plane = ClickProbePoint(from, direction, end, SectionPlane{0, 25});
  EXPECT_DOUBLE_EQ(at_plane[0], 25);
  EXPECT_DOUBLE_EQ(at_plane[2], 1.7);
  const auto behind = ClickProbePoint(from, direction, end, SectionPlane{0, 5});  // behind the eye
  EXPECT_NEAR(behind[0], 39.95, 1e-9);
  const auto beyond = ClickProbePoint(from, direction, end, SectionPlane{0, 50});  // past the sight line
  EXPECT_NEAR(beyond[0], 39.95, 1e-9);
  const auto parallel = ClickProbePoint(from, direction, end, SectionPlane{2, 1.0});
  EXPECT_NEAR(parallel[0], 39.95, 1e-9);
  EXPECT_NEAR(ClickProbePoint(from, direction, end, std::nullopt)[0], 39.95, 1e-9);
}

TEST(ReadoutTextTest, TheWalkAsksForTheBandOfOneErrorEstimate) {
  WalkRecorder walk(glm::vec3(100, 8, 6));
  walk.Record({10, 0, 1.7f}, 100);
  walk.Record({20, 0, 1.7f}, 110);
  ASSERT_TRUE(walk.Request("x").band_sigmas.has_value());
  EXPECT_DOUBLE_EQ(*walk.Request("x").band_sigmas, 1.0);
}

}  // namespace
}  // namespace ts::viewer
