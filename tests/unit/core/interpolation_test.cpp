#include "ts/core/interpolation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ts::core {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double LinearXZ(const Vec3& p) { return 20.0 + 3.0 * p.x - 7.5 * p.z; }
double Curved(const Vec3& p) { return 20.0 + 400.0 * std::exp(-0.1 * (p.x - 5) * (p.x - 5)) * p.z / 3.0 + p.y; }

// Piles at x = 0, 4, 10 with sensors at z = 0.5, 1, 2, 3; the z = 1 and z = 2 sensors stand off the
// centreline, so that together the sensors span all three directions.
std::vector<PointSample> Piles(double (*field)(const Vec3&)) {
  std::vector<PointSample> out;
  for (double x : {0.0, 4.0, 10.0})
    for (double z : {0.5, 1.0, 2.0, 3.0}) {
      const Vec3 p{x, z == 1.0 ? -0.5 : (z == 2.0 ? 0.5 : 0.0), z};
      out.push_back({p, field(p)});
    }
  return out;
}

std::vector<Vec3> PositionsOf(const std::vector<PointSample>& samples) {
  std::vector<Vec3> out;
  for (const auto& s : samples) out.push_back(s.position);
  return out;
}

const GridSpec kGrid = GridSpec::Spanning({-1, -1, 0}, {11, 1, 3.5}, 13, 3, 8);

bool AllFinite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float f) { return std::isfinite(f); });
}

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double f) { return std::isfinite(f); });
}

TEST(InterpolationTest, MethodNamesRoundTrip) {
  for (InterpolationMethod m : kInterpolationMethods) {
    auto parsed = ParseInterpolationMethod(InterpolationMethodName(m));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, m);
  }
  EXPECT_EQ(InterpolationMethodName(InterpolationMethod::kPile), "pile");
  EXPECT_EQ(InterpolationMethodName(InterpolationMethod::kIdw), "idw");
  EXPECT_EQ(InterpolationMethodName(InterpolationMethod::kRbf), "rbf");
  EXPECT_EQ(InterpolationMethodName(InterpolationMethod::kDelaunay), "delaunay");
  EXPECT_EQ(*ParseInterpolationMethod("delaunay"), InterpolationMethod::kDelaunay);
}

TEST(InterpolationTest, UnknownMethodNamesAreRefused) {
  for (const char* name : {"kriging", "", "IDW", "rbf "}) {
    auto parsed = ParseInterpolationMethod(name);
    ASSERT_FALSE(parsed.ok()) << name;
    EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument);
  }
  EXPECT_NE(ParseInterpolationMethod("kriging").status().message().find("kriging"), std::string::npos);
}

TEST(InterpolationTest, EveryMethodReproducesAConstantFieldExactly) {
  const auto samples = Piles([](const Vec3&) { return 12.5; });
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    ASSERT_TRUE(field.ok()) << field.status().ToString();
    for (float v : field->values.values) ASSERT_EQ(v, 12.5f) << InterpolationMethodName(m);
  }
}

TEST(InterpolationTest, EveryMethodIsExactAtTheSamplePoints) {
  const auto samples = Piles(Curved);
  const auto positions = PositionsOf(samples);
  for (InterpolationMethod m : kInterpolationMethods) {
    auto values = InterpolateAt(m, samples, positions);
    ASSERT_TRUE(values.ok()) << values.status().ToString();
    for (std::size_t i = 0; i < samples.size(); ++i)
      EXPECT_NEAR((*values)[i], samples[i].value, 1e-9) << InterpolationMethodName(m) << " sensor " << i;
  }
}

TEST(InterpolationTest, PileAndRbfReproduceAFieldLinearInXAndZ) {
  const auto samples = Piles(LinearXZ);
  std::vector<Vec3> inside;
  for (double x : {0.0, 1.3, 4.0, 7.7, 10.0})
    for (double z : {0.5, 0.9, 1.6, 2.999}) inside.push_back({x, 0.3, z});
  for (InterpolationMethod m : {InterpolationMethod::kPile, InterpolationMethod::kRbf}) {
    auto values = InterpolateAt(m, samples, inside);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < inside.size(); ++i)
      EXPECT_NEAR((*values)[i], LinearXZ(inside[i]), 1e-9) << InterpolationMethodName(m);
  }
}

TEST(InterpolationTest, GridValuesMatchPointValuesInIndexOrder) {
  const auto samples = Piles(Curved);
  std::vector<Vec3> points;
  for (int i = 0; i < kGrid.nx; ++i)
    for (int j = 0; j < kGrid.ny; ++j)
      for (int k = 0; k < kGrid.nz; ++k) points.push_back(kGrid.Point(i, j, k));
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    auto at = InterpolateAt(m, samples, points);
    ASSERT_TRUE(field.ok() && at.ok());
    ASSERT_EQ(field->values.values.size(), points.size());
    for (std::size_t n = 0; n < points.size(); ++n)
      ASSERT_NEAR(field->values.values[n], (*at)[n], 1e-4 * std::abs((*at)[n])) << InterpolationMethodName(m);
  }
}

// Checks every grid point's nearest_sensor_m against a brute-force search over `samples`.
void ExpectNearestSensorDistances(const std::vector<PointSample>& samples, const GridSpec& grid,
                                  const InterpolatedField& field) {
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) {
        const Vec3 p = grid.Point(i, j, k);
        double best = 1e300;
        for (const auto& s : samples)
          best = std::min(best, std::hypot(p.x - s.position.x, p.y - s.position.y, p.z - s.position.z));
        ASSERT_NEAR(field.nearest_sensor_m.values[grid.Index(i, j, k)], best, 1e-5 * (1 + best));
      }
}

TEST(InterpolationTest, NearestSensorDistanceIsEuclideanInMetres) {
  const auto samples = Piles(Curved);
  InterpolationOptions options;
  options.idw.x_scale = 0.1;  // the method's metric must not leak into the distance
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid, options);
    ASSERT_TRUE(field.ok());
    ExpectNearestSensorDistances(samples, kGrid, *field);
  }
}

TEST(InterpolationTest, NearestSensorDistanceIsRightForScatteredSensors) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0, 50), uy(-4, 4), uz(0, 12);
  std::vector<PointSample> samples;
  for (int n = 0; n < 40; ++n) samples.push_back({{ux(rng), uy(rng), uz(rng)}, 1.0});
  const GridSpec up = GridSpec::Spanning({-10, -6, -3}, {60, 6, 15}, 36, 5, 10);
  const GridSpec down = GridSpec::Spanning({60, 6, 15}, {-10, -6, -3}, 36, 5, 10);  // negative spacing
  for (const GridSpec& grid : {up, down}) {
    auto field = Interpolate(InterpolationMethod::kIdw, samples, grid);
    ASSERT_TRUE(field.ok());
    ExpectNearestSensorDistances(samples, grid, *field);
  }
}

TEST(InterpolationTest, NearestSensorDistanceIgnoresDeadSensors) {
  std::vector<PointSample> samples{{{0, 0, 1}, 20.0}, {{5, 0, 1}, kNan}};
  const GridSpec grid = GridSpec::Spanning({5, 0, 1}, {5, 0, 1}, 1, 1, 1);
  auto field = Interpolate(InterpolationMethod::kIdw, samples, grid);
  ASSERT_TRUE(field.ok());
  EXPECT_FLOAT_EQ(field->nearest_sensor_m.values[0], 5.0f);
  EXPECT_EQ(field->nearest_sensor_m.grid.size(), 1u);
}

TEST(InterpolationTest, InterpolateIntoFillsCallerBuffersAndCanSkipTheDistances) {
  const auto samples = Piles(Curved);
  std::vector<float> values(kGrid.size()), nearest(kGrid.size());
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    ASSERT_TRUE(field.ok());
    ASSERT_TRUE(InterpolateInto(m, samples, kGrid, {}, values, nearest).ok());
    EXPECT_EQ(values, field->values.values);
    EXPECT_EQ(nearest, field->nearest_sensor_m.values);
    std::fill(values.begin(), values.end(), 0.0f);
    ASSERT_TRUE(InterpolateInto(m, samples, kGrid, {}, values, {}).ok());
    EXPECT_EQ(values, field->values.values);
    std::vector<float> short_buffer(kGrid.size() - 1);
    EXPECT_EQ(InterpolateInto(m, samples, kGrid, {}, short_buffer, {}).code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(InterpolateInto(m, samples, kGrid, {}, values, short_buffer).code(), StatusCode::kInvalidArgument);
  }
}

// ---- the stability cases of issue 3 that concern interpolation (ctest label `stability`)

TEST(InterpolationStabilityTest, AllSamplesMissingIsAnError) {
  std::vector<PointSample> samples{{{0, 0, 1}, kNan}, {{4, 0, 1}, kNan}};
  const std::vector<Vec3> points{{1, 0, 1}};
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    ASSERT_FALSE(field.ok());
    EXPECT_EQ(field.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(field.status().message(), "no live sensors at this instant");
    EXPECT_EQ(InterpolateAt(m, samples, points).status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(InterpolateAt(m, std::vector<PointSample>{}, points).status().message(),
              "no live sensors at this instant");
  }
}

TEST(InterpolationStabilityTest, NanSamplesAreLeftOut) {
  const auto live = Piles(Curved);
  auto with_dropouts = live;
  with_dropouts.push_back({{2, 0, 1}, kNan});
  with_dropouts.push_back({{6, 0, 2}, std::numeric_limits<double>::infinity()});
  with_dropouts.push_back({{kNan, 0, 2}, 50.0});
  for (InterpolationMethod m : kInterpolationMethods) {
    auto a = Interpolate(m, live, kGrid);
    auto b = Interpolate(m, with_dropouts, kGrid);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->values.values, b->values.values) << InterpolationMethodName(m);
    EXPECT_EQ(a->nearest_sensor_m.values, b->nearest_sensor_m.values);
  }
}

TEST(InterpolationStabilityTest, NegativeValuesAreKeptAsIs) {
  std::vector<PointSample> samples{{{0, 0, 1}, -40.0}, {{4, 0, 1}, -10.0}, {{4, 0, 2}, -25.0}};
  const auto positions = PositionsOf(samples);
  for (InterpolationMethod m : kInterpolationMethods) {
    auto values = InterpolateAt(m, samples, positions);
    ASSERT_TRUE(values.ok());
    for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_NEAR((*values)[i], samples[i].value, 1e-9);
  }
}

TEST(InterpolationStabilityTest, CoincidentSensorsAreAveraged) {
  auto samples = Piles(LinearXZ);
  samples.push_back({{6, 0, 1.5}, 10.0});
  samples.push_back({{6, 0, 1.5}, 20.0});
  const std::vector<Vec3> at{{6, 0, 1.5}};
  for (InterpolationMethod m : kInterpolationMethods) {
    auto values = InterpolateAt(m, samples, at);
    ASSERT_TRUE(values.ok());
    EXPECT_NEAR((*values)[0], 15.0, 1e-9) << InterpolationMethodName(m);
    auto field = Interpolate(m, samples, kGrid);
    ASSERT_TRUE(field.ok());
    EXPECT_TRUE(AllFinite(field->values.values));
  }
}

TEST(InterpolationStabilityTest, CollinearSensorsGiveFiniteFieldsExactAtTheSensors) {
  std::vector<PointSample> samples;
  for (double x : {0.0, 3.0, 5.0, 9.0}) samples.push_back({{x, 0, 1.5}, 20.0 + x * x});
  const auto positions = PositionsOf(samples);
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    auto values = InterpolateAt(m, samples, positions);
    ASSERT_TRUE(field.ok() && values.ok()) << InterpolationMethodName(m);
    EXPECT_TRUE(AllFinite(field->values.values)) << InterpolationMethodName(m);
    for (std::size_t i = 0; i < samples.size(); ++i)
      EXPECT_NEAR((*values)[i], samples[i].value, 1e-9) << InterpolationMethodName(m);
  }
}

TEST(InterpolationStabilityTest, CoplanarSensorsGiveFiniteFieldsExactAtTheSensors) {
  std::vector<PointSample> samples;  // every sensor on the centreline, as in the Memorial Tunnel
  for (double x : {0.0, 4.0, 10.0})
    for (double z : {0.5, 1.5, 3.0}) samples.push_back({{x, 0, z}, Curved({x, 0, z})});
  const auto positions = PositionsOf(samples);
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    auto values = InterpolateAt(m, samples, positions);
    ASSERT_TRUE(field.ok() && values.ok()) << InterpolationMethodName(m);
    EXPECT_TRUE(AllFinite(field->values.values)) << InterpolationMethodName(m);
    for (std::size_t i = 0; i < samples.size(); ++i)
      EXPECT_NEAR((*values)[i], samples[i].value, 1e-9) << InterpolationMethodName(m);
  }
}

TEST(InterpolationStabilityTest, ASingleSensorGivesAConstantField) {
  std::vector<PointSample> samples{{{3, 0.2, 1.1}, 431.0}};
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, samples, kGrid);
    ASSERT_TRUE(field.ok()) << InterpolationMethodName(m);
    for (float v : field->values.values) ASSERT_EQ(v, 431.0f);
  }
}

TEST(InterpolationStabilityTest, PointsFarOutsideTheSensorsGetTheDocumentedExtrapolation) {
  const auto samples = Piles(Curved);
  double lo = 1e300, hi = -1e300;
  for (const auto& s : samples) {
    lo = std::min(lo, s.value);
    hi = std::max(hi, s.value);
  }
  const std::vector<Vec3> far{{-1e6, 0, 1}, {1e6, 1e6, -1e6}, {1e9, -1e9, 1e9}};
  auto pile = InterpolateAt(InterpolationMethod::kPile, samples, far);
  auto clamped = InterpolateAt(InterpolationMethod::kPile, samples, std::vector<Vec3>{{0, 0, 1}});
  ASSERT_TRUE(pile.ok() && clamped.ok());
  EXPECT_DOUBLE_EQ((*pile)[0], (*clamped)[0]);  // upstream of the first pile: the first pile
  // idw and delaunay stay within the samples' range however far away.
  for (InterpolationMethod m : {InterpolationMethod::kIdw, InterpolationMethod::kDelaunay}) {
    auto v = InterpolateAt(m, samples, far);
    ASSERT_TRUE(v.ok());
    for (double x : *v) {
      EXPECT_GE(x, lo) << InterpolationMethodName(m);
      EXPECT_LE(x, hi) << InterpolationMethodName(m);
    }
  }
  // Classic Shepard (every sensor, plain values) tends to the sensors' mean.
  InterpolationOptions classic;
  classic.idw.k_nearest = 0;
  classic.idw.vertical_gradients = false;
  auto idw = InterpolateAt(InterpolationMethod::kIdw, samples, far, classic);
  ASSERT_TRUE(idw.ok());
  double mean = 0;
  for (const auto& s : samples) mean += s.value / static_cast<double>(samples.size());
  EXPECT_NEAR((*idw)[2], mean, 1e-6 * std::abs(mean));
  auto rbf = InterpolateAt(InterpolationMethod::kRbf, samples, far);
  ASSERT_TRUE(rbf.ok());
  EXPECT_TRUE(AllFinite(*rbf));
}

TEST(InterpolationStabilityTest, NoNanOrInfinityEscapesFromExtremeValues) {
  const double big = std::numeric_limits<float>::max();
  std::vector<PointSample> samples{{{0, 0, 0.5}, big}, {{0, 0, 0.5004}, -big}, {{4, 0.5, 1}, 1e-30},
                                   {{4, -0.5, 2}, -big}, {{10, 0, 3}, big}, {{10, 0.3, 1}, 0.0}};
  const GridSpec wide = GridSpec::Spanning({-1e6, -1e3, -1e3}, {1e6, 1e3, 1e3}, 9, 5, 5);
  for (InterpolationMethod m : kInterpolationMethods) {
    auto near = Interpolate(m, samples, kGrid);
    auto far = Interpolate(m, samples, wide);
    ASSERT_TRUE(near.ok() && far.ok()) << InterpolationMethodName(m);
    EXPECT_TRUE(AllFinite(near->values.values)) << InterpolationMethodName(m);
    EXPECT_TRUE(AllFinite(far->values.values)) << InterpolationMethodName(m);
    EXPECT_TRUE(AllFinite(far->nearest_sensor_m.values));
  }
}

TEST(InterpolationStabilityTest, NonFiniteQueryPointsAreRefused) {
  const auto samples = Piles(Curved);
  const std::vector<Vec3> bad{{1, 0, 1}, {kNan, 0, 1}};
  const std::vector<Vec3> huge{{2e9, 0, 1}};
  for (InterpolationMethod m : kInterpolationMethods) {
    EXPECT_EQ(InterpolateAt(m, samples, bad).status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(InterpolateAt(m, samples, huge).status().code(), StatusCode::kInvalidArgument);
  }
}

TEST(InterpolationStabilityTest, MalformedGridsAreRefused) {
  const auto samples = Piles(Curved);
  GridSpec negative = kGrid;
  negative.ny = -2;
  GridSpec nan = kGrid;
  nan.spacing.z = kNan;
  const GridSpec huge = GridSpec::Spanning({0, 0, 0}, {10, 1, 1}, 100000, 1000, 10);
  for (InterpolationMethod m : kInterpolationMethods) {
    EXPECT_EQ(Interpolate(m, samples, negative).status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(Interpolate(m, samples, nan).status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(Interpolate(m, samples, huge).status().code(), StatusCode::kResourceExhausted);
  }
}

TEST(InterpolationStabilityTest, AnEmptyGridGivesEmptyFields) {
  const GridSpec empty = GridSpec::Spanning({0, 0, 0}, {1, 1, 1}, 0, 4, 4);
  for (InterpolationMethod m : kInterpolationMethods) {
    auto field = Interpolate(m, Piles(Curved), empty);
    ASSERT_TRUE(field.ok());
    EXPECT_TRUE(field->values.values.empty());
    EXPECT_TRUE(field->nearest_sensor_m.values.empty());
  }
}

}  // namespace
}  // namespace ts::core
