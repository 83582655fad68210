#include "ts/service/service.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "linear_store_test.h"
#include "ts/core/field_model.h"
#include "ts/core/pile_interpolation.h"
#include "ts/store/experiment_store.h"

namespace ts::service {
namespace {

namespace v1 = ::tunnelsight::v1;
using testing::LinearExperiment;
using testing::LinearTemperature;

class ServiceTest : public testing::LinearStoreTest {
 protected:
  void SetUp() override {
    LinearStoreTest::SetUp();
    if (HasFatalFailure()) return;
    service_ = std::make_unique<Service>(*store_);
  }

  void Import(const core::Experiment& e) { ASSERT_TRUE(store_->Import(e).ok()); }

  v1::Envelope Call(v1::Envelope request) {
    request.set_request_id(41);
    v1::Envelope reply = service_->Handle(request);
    EXPECT_EQ(reply.request_id(), 41u);
    return reply;
  }
  v1::Envelope Metadata(const std::string& name) {
    v1::Envelope e;
    e.mutable_get_metadata_request()->set_experiment(name);
    return Call(e);
  }
  static v1::GetFrameRequest FrameRequest(double t, int nx, int ny, int nz) {
    v1::GetFrameRequest r;
    r.set_experiment("linear-tunnel");
    r.set_time_s(t);
    r.add_fields("temperature");
    r.set_nx(nx);
    r.set_ny(ny);
    r.set_nz(nz);
    return r;
  }
  static void SetRegion(v1::GetFrameRequest& r, core::Vec3 lo, core::Vec3 hi) {
    auto* box = r.mutable_region();
    box->mutable_lo_m()->set_x(lo.x);
    box->mutable_lo_m()->set_y(lo.y);
    box->mutable_lo_m()->set_z(lo.z);
    box->mutable_hi_m()->set_x(hi.x);
    box->mutable_hi_m()->set_y(hi.y);
    box->mutable_hi_m()->set_z(hi.z);
  }
  v1::Envelope Frame(const v1::GetFrameRequest& r) {
    v1::Envelope e;
    *e.mutable_get_frame_request() = r;
    return Call(e);
  }
  static std::vector<float> Values(const v1::GetFrameReply& reply) {
    const std::string& bytes = reply.fields(0).values();
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
    return out;
  }
  static core::GridSpec Grid(const v1::GetFrameReply& r) {
    return {{r.origin_m().x(), r.origin_m().y(), r.origin_m().z()},
            {r.spacing_m().x(), r.spacing_m().y(), r.spacing_m().z()},
            r.nx(),
            r.ny(),
            r.nz()};
  }
  // Checks `reply` is an ErrorReply with `code` and `field` whose message mentions `text`.
  static void ExpectError(const v1::Envelope& reply, v1::ErrorCode code, const std::string& field,
                          const std::string& text) {
    ASSERT_TRUE(reply.has_error()) << reply.DebugString();
    EXPECT_EQ(reply.error().code(), code);
    EXPECT_EQ(reply.error().field(), field);
    EXPECT_NE(reply.error().message().find(text), std::string::npos) << reply.error().message();
  }

  std::unique_ptr<Service> service_;
};

TEST_F(ServiceTest, ListsStoredExperiments) {
  Import(LinearExperiment("another"));
  v1::Envelope request;
  request.mutable_list_experiments_request();
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_list_experiments_reply());
  const auto& list = reply.list_experiments_reply().experiments();
  ASSERT_EQ(list.size(), 2);
  EXPECT_EQ(list[0].name(), "another");
  EXPECT_EQ(list[1].name(), "linear-tunnel");
  EXPECT_EQ(list[1].sensor_count(), 11);
  EXPECT_EQ(list[1].end_time_s(), 30.0);
}

TEST_F(ServiceTest, MetadataCarriesTheWholeExperimentDescription) {
  const v1::Envelope reply = Metadata("linear-tunnel");
  ASSERT_TRUE(reply.has_get_metadata_reply()) << reply.DebugString();
  const v1::GetMetadataReply& m = reply.get_metadata_reply();
  EXPECT_EQ(m.title(), "Linear test tunnel");
  EXPECT_EQ(m.tunnel().length_m(), 100.0);
  EXPECT_EQ(m.tunnel().height_m(), 6.0);
  EXPECT_EQ(m.fire().base_centre_m().x(), 50.0);
  EXPECT_EQ(m.fire().peak_hrr_kw(), 5000.0);
  EXPECT_EQ(m.ventilation().velocity_m_s(), 1.5);
  EXPECT_EQ(m.thresholds().fire_temperature_c(), 350.0);
  EXPECT_EQ(m.ranges().at("temperature_c").max(), 800.0);
  EXPECT_EQ(m.ambient_temperature_c(), 14.5);
  EXPECT_EQ(m.start_time_s(), 0.0);
  EXPECT_EQ(m.end_time_s(), 30.0);
  ASSERT_EQ(m.sensors_size(), 11);
  EXPECT_EQ(m.sensors(9).id(), "PT_40_2");
  EXPECT_EQ(m.sensors(9).kind(), "plate_thermometer");
  EXPECT_EQ(m.sensors(9).unit(), "C");
  EXPECT_EQ(m.sensors(9).position_m().y(), 2.0);
  EXPECT_EQ(m.sensors(10).quantity(), "co");
}

TEST_F(ServiceTest, MetadataCarriesTheCalibrationOfEachMeasuredQuantity) {
  const v1::GetMetadataReply m = Metadata("linear-tunnel").get_metadata_reply();
  ASSERT_EQ(m.calibration_size(), 4);
  EXPECT_EQ(m.calibration(0).quantity(), "o2");
  EXPECT_FALSE(m.calibration(0).has_sensors());
  const v1::QuantityCalibration& co = m.calibration(1);
  EXPECT_EQ(co.quantity(), "co");
  EXPECT_EQ(co.slope_unit(), "ppm/K");
  EXPECT_TRUE(co.has_sensors());  // CO_40
  EXPECT_GT(co.whole().samples(), 0);
  EXPECT_GT(co.default_fit().slope(), 0);
  EXPECT_EQ(m.calibration(3).quantity(), "extinction");
}

TEST_F(ServiceTest, KeyframesAreTheUnionOfTemperatureSampleTimes) {
  const v1::GetMetadataReply m = Metadata("linear-tunnel").get_metadata_reply();
  // The gas analyser's t = 7 is not a temperature keyframe; the plate thermometer's 15 is.
  const std::vector<double> times(m.keyframe_times_s().begin(), m.keyframe_times_s().end());
  EXPECT_EQ(times, (std::vector<double>{0, 10, 15, 20, 30}));
}

TEST_F(ServiceTest, ReproducesAFieldLinearInXAndZExactly) {
  // Upstream of the fire at x = 50, where the default method (trend) is pile alone.
  auto request = FrameRequest(12.5, 7, 3, 5);
  SetRegion(request, {10, -2, 1}, {40, 2, 5});
  const v1::Envelope reply = Frame(request);
  ASSERT_TRUE(reply.has_get_frame_reply()) << reply.DebugString();
  const auto& f = reply.get_frame_reply();
  EXPECT_EQ(f.time_s(), 12.5);
  EXPECT_EQ(f.fields(0).name(), "temperature");
  const core::GridSpec grid = Grid(f);
  const std::vector<float> v = Values(f);
  ASSERT_EQ(v.size(), grid.size());
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) {
        const core::Vec3 p = grid.Point(i, j, k);
        EXPECT_NEAR(v[grid.Index(i, j, k)], LinearTemperature(p.x, p.z, 12.5), 1e-3) << p.x << "," << p.z;
      }
}

TEST_F(ServiceTest, FrameEqualsPileInterpolationOfTheSamplesAtT) {
  // Non-linear data: each value differs, so any mix-up of sensors, times or layout shows.
  core::Experiment e = LinearExperiment("wiggly");
  for (std::size_t s = 0; s < e.sensors.size(); ++s)
    for (std::size_t i = 0; i < e.sensors[s].series.values.size(); ++i)
      e.sensors[s].series.values[i] = static_cast<float>(std::sin(1.0 + 3.0 * s + 0.7 * i) * 100.0 + 200.0);
  Import(e);
  auto request = FrameRequest(17.0, 9, 2, 4);
  request.set_experiment("wiggly");
  const v1::Envelope reply = Frame(request);
  ASSERT_TRUE(reply.has_get_frame_reply()) << reply.DebugString();

  std::vector<core::PointSample> samples;
  for (const auto& s : e.sensors)
    if (s.kind != core::SensorKind::kGasAnalyser) {
      auto one = core::SamplesAt(std::span(&s, 1), core::Quantity::kTemperature, 17.0);
      samples.insert(samples.end(), one.begin(), one.end());
    }
  const core::GridSpec grid = Grid(reply.get_frame_reply());
  const core::ScalarField expected = core::PileInterpolator(samples).Evaluate(grid);
  EXPECT_EQ(Values(reply.get_frame_reply()), expected.values);
}

TEST_F(ServiceTest, DefaultRegionIsTheWholeTunnel) {
  const v1::Envelope reply = Frame(FrameRequest(0, 11, 3, 7));
  ASSERT_TRUE(reply.has_get_frame_reply());
  const core::GridSpec g = Grid(reply.get_frame_reply());
  EXPECT_EQ(g.origin, (core::Vec3{0, -4, 0}));
  EXPECT_EQ(g.spacing, (core::Vec3{10, 4, 1}));
  EXPECT_EQ(Values(reply.get_frame_reply()).size(), 11u * 3u * 7u);
}

TEST_F(ServiceTest, ADropoutIsNotReadAsZero) {
  core::Experiment e = LinearExperiment("dropout");
  // TC_40_3 loses its sample at t = 10: it must read between its t = 0 and t = 20 samples.
  e.sensors[4].series.values[1] = std::numeric_limits<float>::quiet_NaN();
  Import(e);
  auto request = FrameRequest(10, 1, 1, 1);
  request.set_experiment("dropout");
  SetRegion(request, {40, 0, 3}, {40, 0, 3});
  const v1::Envelope reply = Frame(request);
  ASSERT_TRUE(reply.has_get_frame_reply());
  EXPECT_NEAR(Values(reply.get_frame_reply())[0], LinearTemperature(40, 3, 10), 1e-3);
}

TEST_F(ServiceTest, NoTemperatureSensorIsAnErrorNamingTheTime) {
  core::Experiment e = LinearExperiment("gas-only");
  e.sensors.erase(e.sensors.begin(), e.sensors.begin() + 10);
  Import(e);
  auto request = FrameRequest(5, 2, 1, 1);
  request.set_experiment("gas-only");
  ExpectError(Frame(request), v1::ERROR_CODE_INVALID_ARGUMENT, "time_s", "no live sensors");
}

TEST_F(ServiceTest, UnknownExperimentIsNotFoundNamingIt) {
  ExpectError(Metadata("nope"), v1::ERROR_CODE_NOT_FOUND, "experiment", "no experiment named 'nope'");
  auto request = FrameRequest(0, 2, 2, 2);
  request.set_experiment("nope");
  ExpectError(Frame(request), v1::ERROR_CODE_NOT_FOUND, "experiment", "no experiment named 'nope'");
}

TEST_F(ServiceTest, UnknownFieldIsAnErrorNamingTheField) {
  auto request = FrameRequest(0, 2, 2, 2);
  request.add_fields("smoke");
  ExpectError(Frame(request), v1::ERROR_CODE_INVALID_ARGUMENT, "fields", "'smoke'");
}

TEST_F(ServiceTest, EveryFieldIsServedAsTheModelComputesIt) {
  auto request = FrameRequest(12.5, 5, 3, 4);
  request.set_fields(0, "visibility");
  request.add_fields("co");
  request.add_fields("co_error");
  const v1::Envelope reply = Frame(request);
  ASSERT_TRUE(reply.has_get_frame_reply()) << reply.ShortDebugString().substr(0, 300);
  const auto& f = reply.get_frame_reply();
  ASSERT_EQ(f.fields_size(), 3);
  EXPECT_EQ(f.fields(1).name(), "co");
  const core::Experiment e = store_->Load("linear-tunnel").value();
  auto model = core::FieldModel::Create(e).value();
  const core::Field fields[] = {core::Field::kVisibility, core::Field::kCo, core::Field::kCoError};
  const auto expected = model.OnGrid(12.5, fields, Grid(f)).value();
  for (int i = 0; i < 3; ++i) {
    std::vector<float> got(expected.fields[i].values.size());
    ASSERT_EQ(f.fields(i).values().size(), got.size() * sizeof(float));
    std::memcpy(got.data(), f.fields(i).values().data(), f.fields(i).values().size());
    EXPECT_EQ(got, expected.fields[i].values) << f.fields(i).name();
  }
}

TEST_F(ServiceTest, CellCountsWhoseProductWrapsAroundAreRefusedNotServed) {
  // 2^21 * 2^21 * 2^22 = 2^64: a product in 64-bit integers wraps to 0 and passed the limit.
  ExpectError(Frame(FrameRequest(0, 2097152, 2097152, 4194304)), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "nz",
              "18446744073709551616 cells");
}

TEST_F(ServiceTest, ARequestedFieldTwiceIsAnError) {
  auto request = FrameRequest(0, 2, 2, 2);
  request.add_fields("temperature");
  ExpectError(Frame(request), v1::ERROR_CODE_INVALID_ARGUMENT, "fields", "requested twice");
}

TEST_F(ServiceTest, TooManyCellsIsAnErrorNamingTheLargestDimension) {
  ExpectError(Frame(FrameRequest(0, 100, 3000, 20)), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "ny", "6000000 cells");
}

TEST_F(ServiceTest, BadGridAndTimeAreErrorsNamingTheField) {
  ExpectError(Frame(FrameRequest(0, 4, 4, 0)), v1::ERROR_CODE_INVALID_ARGUMENT, "nz", "nz must be at least 1");
  ExpectError(Frame(FrameRequest(std::nan(""), 4, 4, 4)), v1::ERROR_CODE_INVALID_ARGUMENT, "time_s", "finite");
  auto request = FrameRequest(0, 4, 4, 4);
  SetRegion(request, {50, 0, 0}, {20, 1, 1});
  ExpectError(Frame(request), v1::ERROR_CODE_INVALID_ARGUMENT, "region", "on x");
}

TEST_F(ServiceTest, NonRequestsAreRefused) {
  v1::Envelope hello;
  hello.mutable_hello()->set_protocol_version(1);
  ExpectError(Call(hello), v1::ERROR_CODE_INVALID_ARGUMENT, "hello", "first message");
  ExpectError(Call(v1::Envelope()), v1::ERROR_CODE_INVALID_ARGUMENT, "body", "no request");
  v1::Envelope reply;
  reply.mutable_get_frame_reply();
  ExpectError(Call(reply), v1::ERROR_CODE_INVALID_ARGUMENT, "body", "'get_frame_reply' is a reply");
}

TEST_F(ServiceTest, LoadsEachExperimentOnce) {
  Metadata("linear-tunnel");
  Frame(FrameRequest(0, 2, 2, 2));
  Metadata("nope");
  EXPECT_EQ(service_->cache().loads(), 2u);  // linear-tunnel once, and the failed "nope"
  EXPECT_EQ(service_->cache().size(), 1u);
}

}  // namespace
}  // namespace ts::service
