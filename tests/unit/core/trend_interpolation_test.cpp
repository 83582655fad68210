#include "ts/core/trend_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ts/core/correlations.h"
#include "ts/core/field_model.h"
#include "ts/core/interpolation.h"

namespace ts::core {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A 30 MW fire at x = 100 m in a 400 x 9 x 6 m tunnel, 1.5 m/s towards +x (SyntheticFire's defaults).
TunnelScene Scene() {
  TunnelScene s;
  s.known = true;
  s.tunnel = {400, 9, 6, "rectangular"};
  s.fire.base_centre = {100, 0, 0};
  s.fire.size_m = {3, 2, 0.5};
  s.fire.peak_hrr_kw = 30000;
  s.ventilation = {"longitudinal", 1.5, "+x"};
  return s;
}

InterpolationOptions TrendWith(const TunnelScene& scene) {
  InterpolationOptions o;
  o.trend.scene = scene;
  return o;
}

// SyntheticFire (physics.md 4.7) with a flame over the fire that no sensor sees: 900 degC along a
// line leaning 45 degrees downstream from the burner's edge to the ceiling, 1.5 m thick.
double FlamedField(const Vec3& p) {
  const SyntheticFire fire;  // x_fire 100 m, 30 MW, 1.5 m/s
  const double off_axis = (p.x - 101.5 - p.z) / std::sqrt(2.0);
  const double flame = 20 + 880 * std::exp(-std::pow(off_axis / 1.5, 2) - std::pow(p.y / 1.5, 2));
  return std::max(fire.TemperatureC(p, 600), flame);
}

// Piles every 12 m at x = 1, 13, ... 397 (the nearest to the fire at 97 and 109 m), six heights.
std::vector<PointSample> Stations(double (*field)(const Vec3&)) {
  std::vector<PointSample> out;
  for (double x = 1; x < 400; x += 12)
    for (double z : {0.5, 1.5, 2.5, 3.5, 4.5, 5.5}) out.push_back({{x, 0, z}, field({x, 0, z})});
  return out;
}

double Rms(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

std::vector<Vec3> PointsAroundTheFire() {
  std::vector<Vec3> out;
  for (double x = 90; x <= 120; x += 0.5)
    for (double y : {-3.0, 0.0, 3.0})
      for (double z = 0.25; z < 6; z += 0.5) out.push_back({x, y, z});
  return out;
}

std::vector<double> Expect(const Result<std::vector<double>>& r) {
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? *r : std::vector<double>{};
}

TEST(TrendInterpolation, IsTheDefaultMethodAndParsesByName) {
  EXPECT_EQ(kDefaultInterpolationMethod, InterpolationMethod::kTrend);
  EXPECT_EQ(InterpolationMethodName(InterpolationMethod::kTrend), "trend");
  auto m = ParseInterpolationMethod("trend");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(*m, InterpolationMethod::kTrend);
  EXPECT_EQ(FieldModelOptions{}.method, InterpolationMethod::kTrend);
}

TEST(TrendInterpolation, IsExactAtTheSensors) {
  const auto samples = Stations(FlamedField);
  std::vector<Vec3> at;
  for (const auto& s : samples) at.push_back(s.position);
  const auto v = Expect(InterpolateAt(InterpolationMethod::kTrend, samples, at, TrendWith(Scene())));
  ASSERT_EQ(v.size(), samples.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], samples[i].value, 1e-9) << i;
}

TEST(TrendInterpolation, ReproducesAFlameNoSensorSeesBetterThanPile) {
  const auto samples = Stations(FlamedField);
  auto fit = FitTemperatureTrend(samples, TrendWith(Scene()));
  ASSERT_TRUE(fit.ok());
  EXPECT_TRUE(fit->active()) << fit->fallback();
  const auto points = PointsAroundTheFire();
  std::vector<double> truth;
  for (const Vec3& p : points) truth.push_back(FlamedField(p));
  const auto trend = Expect(InterpolateAt(InterpolationMethod::kTrend, samples, points, TrendWith(Scene())));
  const auto pile = Expect(InterpolateAt(InterpolationMethod::kPile, samples, points));
  EXPECT_LT(Rms(trend, truth), 0.8 * Rms(pile, truth));
}

TEST(TrendInterpolation, IsPileAwayFromTheFlameZone) {
  const auto samples = Stations(FlamedField);
  const std::vector<Vec3> far{{20, 0, 3}, {300, 2, 5}, {60, -4, 0.5}};
  EXPECT_EQ(Expect(InterpolateAt(InterpolationMethod::kTrend, samples, far, TrendWith(Scene()))),
            Expect(InterpolateAt(InterpolationMethod::kPile, samples, far)));
}

TEST(TrendInterpolation, IsContinuousAcrossTheFlameZone) {
  // Every 1 mm along the tunnel through the zone: its steepest slopes are about 11 K/cm, so a step
  // stays under 2 K; an edge that jumped would show hundreds of kelvin.
  const auto samples = Stations(FlamedField);
  for (double z : {0.1, 1.0, 3.0}) {
    std::vector<Vec3> line;
    for (double x = 85; x <= 125; x += 0.001) line.push_back({x, 0.5, z});
    const auto v = Expect(InterpolateAt(InterpolationMethod::kTrend, samples, line, TrendWith(Scene())));
    for (std::size_t i = 1; i < v.size(); ++i) ASSERT_LT(std::abs(v[i] - v[i - 1]), 2.0) << line[i].x << " " << z;
  }
}

TEST(TrendInterpolation, TheFlameNeverExceedsAThermocoupleItCovers) {
  // A station right behind the fire reads 300 degC: the flame is capped there.
  auto samples = Stations(FlamedField);
  for (double z : {0.5, 1.5, 2.5}) samples.push_back({{102, 0, z}, 300.0});
  auto fit = FitTemperatureTrend(samples, TrendWith(Scene()));
  ASSERT_TRUE(fit.ok());
  ASSERT_TRUE(fit->active()) << fit->fallback();
  EXPECT_LT(fit->amplitude(), 1.0);
  for (const auto& s : samples) EXPECT_LE(20 + fit->ExcessAt(s.position), std::max(s.value, 20.0) + 1e-9);
}

// Every fallback gives exactly the plain method's values and says why.
void ExpectFallback(const std::vector<PointSample>& samples, const InterpolationOptions& o, const char* why) {
  auto fit = FitTemperatureTrend(samples, o);
  ASSERT_TRUE(fit.ok()) << fit.status().ToString();
  EXPECT_FALSE(fit->active());
  EXPECT_NE(fit->fallback().find(why), std::string::npos) << fit->fallback();
  const auto points = PointsAroundTheFire();
  EXPECT_EQ(Expect(InterpolateAt(InterpolationMethod::kTrend, samples, points, o)),
            Expect(InterpolateAt(o.trend_background, samples, points, o)));
}

TEST(TrendInterpolation, FallsBackWithoutAScene) {
  ExpectFallback(Stations(FlamedField), InterpolationOptions{}, "no scene");
}

TEST(TrendInterpolation, FallsBackWithOneSensor) {
  ExpectFallback({{{103, 0, 1}, 500.0}}, TrendWith(Scene()), "fewer than 4");
}

TEST(TrendInterpolation, FallsBackWhenAllSensorsStandAtOneStation) {
  std::vector<PointSample> one;
  for (double z : {0.5, 2.0, 4.0, 5.5}) one.push_back({{112, 0, z}, 40 + 30 * z});
  ExpectFallback(one, TrendWith(Scene()), "one station");
}

TEST(TrendInterpolation, FallsBackWithoutAHeatRelease) {
  TunnelScene s = Scene();
  s.fire.peak_hrr_kw.reset();
  ExpectFallback(Stations(FlamedField), TrendWith(s), "heat release");
}

TEST(TrendInterpolation, FallsBackWithoutAFirePositionOrSize) {
  TunnelScene s = Scene();
  s.fire = {};  // what an experiment without a fire has: no size, no heat release
  s.fire.peak_hrr_kw = 30000;
  ExpectFallback(Stations(FlamedField), TrendWith(s), "fire size");
  s = Scene();
  s.fire.base_centre = {900, 0, 0};
  ExpectFallback(Stations(FlamedField), TrendWith(s), "outside the tunnel");
}

TEST(TrendInterpolation, FallsBackWithTransverseOrUnknownLongitudinalVentilation) {
  TunnelScene s = Scene();
  s.ventilation = {"transverse", std::nullopt, "+x"};
  ExpectFallback(Stations(FlamedField), TrendWith(s), "transverse");
  s.ventilation = {"longitudinal", std::nullopt, "+x"};
  ExpectFallback(Stations(FlamedField), TrendWith(s), "without a velocity");
}

TEST(TrendInterpolation, FallsBackWhenAThermocoupleInTheZoneReadsAmbient) {
  auto samples = Stations(FlamedField);
  samples.push_back({{102, 0, 1}, 20.0});
  ExpectFallback(samples, TrendWith(Scene()), "at or below ambient");
}

TEST(TrendInterpolation, FallsBackWhenTheFitDiverges) {
  TunnelScene s = Scene();
  s.fire.peak_hrr_kw = std::numeric_limits<double>::infinity();
  ExpectFallback(Stations(FlamedField), TrendWith(s), "heat release");
  s = Scene();
  s.heat_of_combustion_kj_kg = 0;
  ExpectFallback(Stations(FlamedField), TrendWith(s), "heat of combustion");
  s = Scene();
  s.ambient_c = kNan;
  ExpectFallback(Stations(FlamedField), TrendWith(s), "ambient");
}

TEST(TrendInterpolation, LeavesNanReadingsOutAndStaysExactAtTheLiveOnes) {
  auto samples = Stations(FlamedField);
  samples[5].value = kNan;
  samples[40].value = kNan;
  std::vector<Vec3> at;
  for (const auto& s : samples) at.push_back(s.position);
  const auto v = Expect(InterpolateAt(InterpolationMethod::kTrend, samples, at, TrendWith(Scene())));
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_TRUE(std::isfinite(v[i])) << i;
    if (std::isfinite(samples[i].value)) {
      EXPECT_NEAR(v[i], samples[i].value, 1e-9) << i;
    }
  }
}

TEST(TrendInterpolation, StaysFiniteOnHardCases) {
  const auto samples = Stations(FlamedField);
  const std::vector<Vec3> points{{100, 0, 0}, {101.5, 0, 0}, {1e8, -1e8, 1e8}, {-1e8, 0, -5}, {100, 0, 1e-12}};
  std::vector<TunnelScene> scenes(5, Scene());
  scenes[0].fire.peak_hrr_kw = 1e300;                    // continuous flame over the whole tunnel
  scenes[1].fire.size_m = {1e-12, 1e-12, 0};             // a point fire
  scenes[2].ventilation.velocity_m_s = 1e300;            // a flat flame
  scenes[3].ventilation = {"longitudinal", -2.0, "-x"};  // towards -x
  scenes[4].heat_of_combustion_kj_kg = 1e-300;
  for (const TunnelScene& s : scenes) {
    const auto v = Expect(InterpolateAt(InterpolationMethod::kTrend, samples, points, TrendWith(s)));
    for (double x : v) EXPECT_TRUE(std::isfinite(x));
    auto grid = Interpolate(InterpolationMethod::kTrend, samples,
                            GridSpec::Spanning({0, -4.5, 0}, {400, 4.5, 6}, 81, 5, 7), TrendWith(s));
    ASSERT_TRUE(grid.ok());
    for (float x : grid->values.values) EXPECT_TRUE(std::isfinite(x));
  }
}

TEST(TrendInterpolation, GridAndPointsAgree) {
  const auto samples = Stations(FlamedField);
  const GridSpec grid = GridSpec::Spanning({90, -4.5, 0}, {120, 4.5, 6}, 31, 5, 13);
  auto field = Interpolate(InterpolationMethod::kTrend, samples, grid, TrendWith(Scene()));
  ASSERT_TRUE(field.ok());
  std::vector<Vec3> points;
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) points.push_back(grid.Point(i, j, k));
  const auto at = Expect(InterpolateAt(InterpolationMethod::kTrend, samples, points, TrendWith(Scene())));
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_NEAR(field->values.values[i], at[i], 1e-3 * (1 + std::abs(at[i])));
}

TEST(TrendInterpolation, RefusesBadOptions) {
  InterpolationOptions o = TrendWith(Scene());
  o.trend_background = InterpolationMethod::kTrend;
  EXPECT_FALSE(InterpolateAt(InterpolationMethod::kTrend, Stations(FlamedField), {{{1, 0, 1}}}, o).ok());
  o = TrendWith(Scene());
  o.trend.spread = -1;
  EXPECT_FALSE(InterpolateAt(InterpolationMethod::kTrend, Stations(FlamedField), {{{1, 0, 1}}}, o).ok());
}

// The flamed field sampled by thermocouple stations at t = 0 and 10 s, in an experiment stating
// the scene's fire and ventilation.
Experiment FlamedExperiment() {
  Experiment e;
  e.info.tunnel = Scene().tunnel;
  e.info.fire = Scene().fire;
  e.info.ventilation = Scene().ventilation;
  int n = 0;
  for (const auto& s : Stations(FlamedField)) {
    Sensor sensor;
    sensor.id = "TC_" + std::to_string(n++);
    sensor.position = s.position;
    sensor.series = {{0, 10}, {static_cast<float>(s.value), static_cast<float>(s.value)}};
    e.sensors.push_back(sensor);
  }
  return e;
}

TEST(TrendInterpolation, FieldModelTakesTheSceneFromTheExperiment) {
  const Experiment e = FlamedExperiment();
  auto model = FieldModel::Create(e);
  ASSERT_TRUE(model.ok());
  const Field temperature[] = {Field::kTemperature};
  const std::vector<Vec3> flame{{103, 0, 1.2}};
  auto v = model->At(5, temperature, flame);
  ASSERT_TRUE(v.ok());
  EXPECT_GT((*v)[0][0], 400);  // pile alone reads the 92 and 112 m stations: under 200 degC there
}

TEST(TrendInterpolation, AWalkThroughTheFlameAtAKnotEqualsTheProbe) {
  // AtEach at a data knot takes the knot cache's prepared pile and flame: the same as At's own fit.
  const Experiment e = FlamedExperiment();
  auto model = FieldModel::Create(e);
  ASSERT_TRUE(model.ok());
  const Field temperature[] = {Field::kTemperature};
  const std::vector<Vec3> points{{103, 0, 1.2}, {101, 0.5, 0.4}, {60, 0, 3}};
  const std::vector<double> at_knot(points.size(), 10.0);
  auto walk = model->AtEach(at_knot, temperature, points);
  auto probe = model->At(10, temperature, points);
  ASSERT_TRUE(walk.ok() && probe.ok());
  EXPECT_GT((*probe)[0][0], 400);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_DOUBLE_EQ((*walk)[0][i], (*probe)[0][i]) << i;
}

}  // namespace
}  // namespace ts::core
