#include "ts/stream/scene_spec.h"

#include <gtest/gtest.h>

namespace ts::stream {
namespace {

class SceneSpecTest : public ::testing::Test {
 protected:
  SceneSpecTest() {
    spec_.set_experiment("memorial-615b");
    spec_.add_fields("temperature");
    spec_.set_nx(10);
    spec_.set_ny(4);
    spec_.set_nz(5);
  }
  Result<ScenePlan> Check(const SceneLimits& limits = {}) { return CheckSceneSpec(spec_, tunnel_, limits); }
  // The error's field, or "" when the spec passed.
  std::string FieldOfError(const SceneLimits& limits = {}) {
    auto checked = Check(limits);
    return checked.status().field();
  }
  StatusCode CodeOfError() {
    auto checked = Check();
    return checked.status().code();
  }
  ScenePlan Plan() { return (Check()).value(); }

  core::Tunnel tunnel_{100.0, 8.0, 6.0, "rectangular"};
  v1::SceneSpec spec_;
};

TEST_F(SceneSpecTest, NoRegionSpansTheWholeTunnel) {
  const ScenePlan plan = Plan();
  EXPECT_EQ(plan.grid.nx, 10);
  EXPECT_DOUBLE_EQ(plan.grid.origin.x, 0);
  EXPECT_DOUBLE_EQ(plan.grid.origin.y, -4);
  EXPECT_DOUBLE_EQ(plan.grid.Point(9, 3, 4).x, 100);
  EXPECT_DOUBLE_EQ(plan.grid.Point(9, 3, 4).y, 4);
  EXPECT_DOUBLE_EQ(plan.grid.Point(9, 3, 4).z, 6);
  EXPECT_EQ(plan.method, core::kDefaultInterpolationMethod);
}

TEST_F(SceneSpecTest, AnXPlaneHasOnePointAlongXAtItsPosition) {
  spec_.mutable_plane()->set_axis(v1::AXIS_X);
  spec_.mutable_plane()->set_position_m(42.5);
  spec_.set_nx(0);  // forced to 1 whatever it says
  const ScenePlan plan = Plan();
  EXPECT_EQ(plan.grid.nx, 1);
  EXPECT_EQ(plan.grid.ny, 4);
  EXPECT_DOUBLE_EQ(plan.grid.origin.x, 42.5);
  EXPECT_DOUBLE_EQ(plan.grid.Point(0, 3, 4).z, 6);
}

TEST_F(SceneSpecTest, AZPlaneHasOnePointAlongZ) {
  spec_.mutable_plane()->set_axis(v1::AXIS_Z);
  spec_.mutable_plane()->set_position_m(2);
  const ScenePlan plan = Plan();
  EXPECT_EQ(plan.grid.nz, 1);
  EXPECT_EQ(plan.grid.nx, 10);
  EXPECT_DOUBLE_EQ(plan.grid.origin.z, 2);
}

TEST_F(SceneSpecTest, APlaneOutsideTheTunnelNamesItsPosition) {
  spec_.mutable_plane()->set_axis(v1::AXIS_Y);
  spec_.mutable_plane()->set_position_m(4.5);
  EXPECT_EQ(FieldOfError(), "spec.plane.position_m");
}

TEST_F(SceneSpecTest, APlaneWithoutAnAxisIsRefused) {
  spec_.mutable_plane()->set_position_m(1);
  EXPECT_EQ(FieldOfError(), "spec.plane.axis");
}

TEST_F(SceneSpecTest, NoFieldIsRefused) {
  spec_.clear_fields();
  EXPECT_EQ(FieldOfError(), "spec.fields");
}

TEST_F(SceneSpecTest, UnknownAndRepeatedFieldsAreRefused) {
  spec_.add_fields("smoke");
  EXPECT_EQ(FieldOfError(), "spec.fields");
  spec_.mutable_fields()->RemoveLast();
  spec_.add_fields("temperature");
  EXPECT_EQ(FieldOfError(), "spec.fields");
}

TEST_F(SceneSpecTest, EveryCoreFieldIsAccepted) {
  spec_.clear_fields();
  for (const char* f : {"temperature", "optical_density", "extinction", "visibility", "o2", "co", "co2"}) {
    spec_.add_fields(f);
  }
  EXPECT_EQ(Plan().fields.size(), 7u);
}

TEST_F(SceneSpecTest, ZeroPointsAlongAnAxisNamesIt) {
  spec_.set_ny(0);
  EXPECT_EQ(FieldOfError(), "spec.ny");
}

TEST_F(SceneSpecTest, TooManyPointsIsResourceExhaustedNamingTheLargest) {
  spec_.set_nx(4000);
  spec_.set_ny(40);
  spec_.set_nz(30);
  EXPECT_EQ(CodeOfError(), StatusCode::kResourceExhausted);
  EXPECT_EQ(FieldOfError(), "spec.nx");
}

TEST_F(SceneSpecTest, HugeAxesDoNotOverflowTheLimitCheck) {
  spec_.set_nx(2'000'000'000);
  spec_.set_ny(2'000'000'000);
  spec_.set_nz(2'000'000'000);
  EXPECT_EQ(CodeOfError(), StatusCode::kResourceExhausted);
}

TEST_F(SceneSpecTest, AKeyframeTooBigForOneMessageNamesTheFields) {
  SceneLimits limits;
  limits.max_message_bytes = 9'000;  // 200 points x 4 bytes x 7 fields (and the header) do not fit
  spec_.clear_fields();
  for (const char* f : {"temperature", "optical_density", "extinction", "visibility", "o2", "co", "co2"}) {
    spec_.add_fields(f);
  }
  EXPECT_EQ(FieldOfError(limits), "spec.fields");
  spec_.set_encoding(v1::ENCODING_QUANT8);
  EXPECT_EQ(FieldOfError(limits), "");
}

TEST_F(SceneSpecTest, UnknownMethodIsRefused) {
  spec_.set_method("kriging");
  EXPECT_EQ(FieldOfError(), "spec.method");
  spec_.set_method("idw");
  EXPECT_EQ(Plan().method, core::InterpolationMethod::kIdw);
}

TEST_F(SceneSpecTest, UnknownEncodingIsRefused) {
  spec_.set_encoding(static_cast<v1::Encoding>(7));
  EXPECT_EQ(FieldOfError(), "spec.encoding");
}

TEST_F(SceneSpecTest, ABoxMustLieInsideTheTunnel) {
  auto* box = spec_.mutable_box();
  box->mutable_lo_m()->set_x(10);
  box->mutable_lo_m()->set_y(-1);
  box->mutable_hi_m()->set_x(20);
  box->mutable_hi_m()->set_y(1);
  box->mutable_hi_m()->set_z(7);  // the tunnel is 6 m high
  EXPECT_EQ(FieldOfError(), "spec.box.hi_m");
  box->mutable_hi_m()->set_z(3);
  const ScenePlan plan = Plan();
  EXPECT_DOUBLE_EQ(plan.grid.origin.x, 10);
  EXPECT_DOUBLE_EQ(plan.grid.Point(9, 3, 4).z, 3);
}

TEST_F(SceneSpecTest, ABoxWithLoAboveHiIsRefused) {
  auto* box = spec_.mutable_box();
  box->mutable_lo_m()->set_x(20);
  box->mutable_hi_m()->set_x(10);
  EXPECT_EQ(FieldOfError(), "spec.box");
}

TEST_F(SceneSpecTest, ValueBytesFollowTheEncodingAndNearestSensor) {
  spec_.set_encoding(v1::ENCODING_QUANT16);
  spec_.set_nearest_sensor(true);
  EXPECT_EQ(Plan().value_bytes(), 200u * 2 * 2);
}

}  // namespace
}  // namespace ts::stream
