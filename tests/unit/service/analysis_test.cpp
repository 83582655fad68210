// The analysis requests through Service::Handle on the linear tunnel, whose temperature is known in
// closed form (test_experiment.h): histories, a front moving at a known speed, A against a copy of
// itself lit 10 s later, and the difference section; each refusal names its request field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "linear_store_test.h"
#include "ts/service/service.h"

namespace ts::service {
namespace {

namespace v1 = ::tunnelsight::v1;
using testing::LinearExperiment;
using testing::LinearTemperature;

void Set(v1::Vec3* v, const core::Vec3& p) {
  v->set_x(p.x);
  v->set_y(p.y);
  v->set_z(p.z);
}

class AnalysisTest : public testing::LinearStoreTest {
 protected:
  void SetUp() override {
    LinearStoreTest::SetUp();
    if (HasFatalFailure()) return;
    core::Experiment later = LinearExperiment("linear-later");
    later.info.fire.ignition_s = 10.0;  // the same record, lit 10 s into it
    ASSERT_TRUE(store_->Import(later).ok());
    service_ = std::make_unique<Service>(*store_, ServiceOptions{});
  }
  v1::Envelope Call(v1::Envelope request) { return service_->Handle(request); }

  static v1::Envelope History(std::vector<core::Vec3> points, std::vector<std::string> fields, double every) {
    v1::Envelope e;
    auto* r = e.mutable_history_request();
    r->set_experiment("linear-tunnel");
    for (const auto& f : fields) r->add_fields(f);
    for (const auto& p : points) Set(r->add_points(), p);
    r->mutable_times()->set_every_s(every);
    r->set_method("pile");
    return e;
  }
  static v1::Envelope Compare(const std::string& b, double shift) {
    v1::Envelope e;
    auto* r = e.mutable_compare_request();
    r->set_experiment_a("linear-tunnel");
    r->set_experiment_b(b);
    r->set_time_shift_s(shift);
    r->add_sensor_ids("TC_40_3");
    r->set_method("pile");
    r->set_include_series(true);
    return e;
  }

  std::unique_ptr<Service> service_;
};

TEST_F(AnalysisTest, AHistoryReproducesTheLinearField) {
  const v1::Envelope reply = Call(History({{25, 0, 2}, {55, 1, 4}}, {"temperature"}, 5));
  ASSERT_TRUE(reply.has_history_reply()) << reply.error().message();
  const auto& h = reply.history_reply();
  ASSERT_EQ(h.times_s_size(), 7);  // 0, 5, ... 30
  const auto& v = h.fields(0).values();
  EXPECT_EQ(h.fields(0).unit(), "C");
  for (int t = 0; t < 7; ++t) {
    EXPECT_NEAR(v[t], LinearTemperature(25, 2, h.times_s(t)), 1e-3);
    EXPECT_NEAR(v[7 + t], LinearTemperature(55, 4, h.times_s(t)), 1e-3);
  }
}

TEST_F(AnalysisTest, EveryZeroMeansTheExperimentsOwnSampleTimes) {
  const v1::Envelope reply = Call(History({{40, 0, 3}}, {"temperature"}, 0));
  ASSERT_TRUE(reply.has_history_reply()) << reply.error().message();
  const auto& t = reply.history_reply().times_s();
  EXPECT_EQ(std::vector<double>(t.begin(), t.end()), (std::vector<double>{0, 10, 15, 20, 30}));
}

TEST_F(AnalysisTest, AStandingDoseStartsAtZeroAndNeverFalls) {
  const v1::Envelope reply = Call(History({{60, 0, 5}}, {"fed", "temperature"}, 10));
  ASSERT_TRUE(reply.has_history_reply()) << reply.error().message();
  const auto& fed = reply.history_reply().fields(0);
  EXPECT_EQ(fed.name(), "fed");
  EXPECT_EQ(fed.values(0), 0.0f);
  for (int t = 1; t < fed.values_size(); ++t) EXPECT_GE(fed.values(t), fed.values(t - 1));
  EXPECT_GT(fed.values(fed.values_size() - 1), 0.0f);
}

TEST_F(AnalysisTest, HistoryRefusalsNameTheirField) {
  EXPECT_EQ(Call(History({}, {"temperature"}, 5)).error().field(), "points");
  EXPECT_EQ(Call(History({{1, 0, 1}}, {"nope"}, 5)).error().field(), "fields");
  EXPECT_EQ(Call(History({{500, 0, 1}}, {"temperature"}, 5)).error().field(), "points");
  const v1::Envelope many = Call(History({{1, 0, 1}}, {"temperature"}, 1e-5));
  EXPECT_EQ(many.error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED);
  EXPECT_EQ(many.error().field(), "times.every_s");
  v1::Envelope vast = History({{1, 0, 1}}, {"fed"}, 1e299);  // two times, but 1e300 s of standing dose
  vast.mutable_history_request()->mutable_times()->set_from_s(-1e300);
  vast.mutable_history_request()->mutable_times()->set_to_s(1e300);
  EXPECT_EQ(Call(vast).error().code(), v1::ERROR_CODE_RESOURCE_EXHAUSTED);
  v1::Envelope backwards = History({{1, 0, 1}}, {"temperature"}, 5);
  backwards.mutable_history_request()->mutable_times()->set_from_s(20);
  backwards.mutable_history_request()->mutable_times()->set_to_s(10);
  EXPECT_EQ(Call(backwards).error().field(), "times.to_s");
}

// T = 20 + 0.5 x + 10 z + 0.1 t rises along x, so at z = 3 the level 65 is reached from
// x = 30 - 0.2 t on: upstream of the fire (x = 50) the front creeps towards -x at 0.2 m/s.
TEST_F(AnalysisTest, TheFrontOfALinearFieldMovesAtItsClosedFormSpeed) {
  v1::Envelope e;
  auto* r = e.mutable_front_request();
  r->set_experiment("linear-tunnel");
  r->set_field("temperature");
  r->set_level(65);
  r->set_z_m(3);
  r->set_nx(101);
  r->mutable_times()->set_every_s(1);
  r->set_method("pile");
  const v1::Envelope reply = Call(e);
  ASSERT_TRUE(reply.has_front_reply()) << reply.error().message();
  const auto& f = reply.front_reply();
  ASSERT_EQ(f.fronts_size(), 31);
  EXPECT_NEAR(f.fronts(0).upstream_x_m(), 30.0, 1e-3);
  EXPECT_NEAR(f.fronts(25).upstream_x_m(), 25.0, 1e-3);
  EXPECT_NEAR(f.upstream_speed_m_s(), 0.2, 1e-4);
  EXPECT_DOUBLE_EQ(f.fronts(10).downstream_x_m(), 100.0);  // reached to the portal
  EXPECT_NEAR(f.arrivals(26).time_s(), 20.0, 1e-3);        // x = 26 m
  EXPECT_FALSE(f.arrivals(20).has_time_s());               // x = 20 m: 30 s only reach 24 m
  EXPECT_EQ(f.values_size(), 31 * 101);
}

TEST_F(AnalysisTest, FrontRefusalsNameTheirField) {
  v1::Envelope e;
  auto* r = e.mutable_front_request();
  r->set_experiment("linear-tunnel");
  r->set_field("temperature_error");
  EXPECT_EQ(Call(e).error().field(), "field");
  r->set_field("temperature");
  r->set_level(std::nan(""));
  EXPECT_EQ(Call(e).error().field(), "level");
  r->set_level(50);
  r->set_z_m(7);
  EXPECT_EQ(Call(e).error().field(), "z_m");
  r->clear_z_m();
  r->set_nx(1);
  EXPECT_EQ(Call(e).error().field(), "nx");
}

TEST_F(AnalysisTest, ACopyLitLaterIsAheadByTheDelayUntilShifted) {
  // B's ignition 10 s into the record: on time since ignition B reads T(t + 10), 1 C more.
  const v1::Envelope ahead = Call(Compare("linear-later", 0));
  ASSERT_TRUE(ahead.has_compare_reply()) << ahead.error().message();
  const auto& c = ahead.compare_reply().comparisons(0);
  EXPECT_NEAR(c.rms_difference(), 1.0, 1e-4);
  EXPECT_DOUBLE_EQ(c.peak_time_shift_s(), -10.0);  // B peaks at the end of its record, 20 s after ignition
  EXPECT_EQ(ahead.compare_reply().ignition_b_s(), 10.0);
  const v1::Envelope aligned = Call(Compare("linear-later", 10));
  ASSERT_TRUE(aligned.has_compare_reply()) << aligned.error().message();
  EXPECT_NEAR(aligned.compare_reply().comparisons(0).rms_difference(), 0.0, 1e-6);
  EXPECT_NEAR(aligned.compare_reply().comparisons(0).relative_difference(), 0.0, 1e-6);
  EXPECT_EQ(aligned.compare_reply().comparisons(0).values_b_size(), 4);
}

TEST_F(AnalysisTest, BsPeakBetweenAsSamplesIsFoundOnBsOwnSamples) {
  core::Experiment five = LinearExperiment("linear-five");
  five.info.fire.ignition_s = 5.0;  // B's last sample, its peak, falls at 25 s since ignition
  ASSERT_TRUE(store_->Import(five).ok());
  const v1::Envelope reply = Call(Compare("linear-five", 0));
  ASSERT_TRUE(reply.has_compare_reply()) << reply.error().message();
  const auto& c = reply.compare_reply().comparisons(0);
  EXPECT_DOUBLE_EQ(c.peak_b_time_s(), 25.0);  // A's samples are at 0, 10, 20, 30 s only
  EXPECT_NEAR(c.peak_b(), LinearTemperature(40, 3, 30), 1e-3);
  EXPECT_NEAR(c.rms_difference(), 0.5, 1e-4);  // on A's times B reads T(t + 5)
}

TEST_F(AnalysisTest, CompareSummarisesEachQuantity) {
  v1::Envelope e = Compare("linear-tunnel", 0);
  e.mutable_compare_request()->clear_sensor_ids();
  const v1::Envelope reply = Call(e);
  ASSERT_TRUE(reply.has_compare_reply()) << reply.error().message();
  ASSERT_GE(reply.compare_reply().summary_size(), 1);
  EXPECT_EQ(reply.compare_reply().summary(0).quantity(), "temperature");
  EXPECT_EQ(reply.compare_reply().summary(0).comparisons(), 10);  // 9 thermocouples and the plate
}

TEST_F(AnalysisTest, CompareRefusalsNameTheirField) {
  EXPECT_EQ(Call(Compare("nope", 0)).error().field(), "experiment_b");
  v1::Envelope unknown = Compare("linear-tunnel", 0);
  unknown.mutable_compare_request()->add_sensor_ids("TC_NOPE");
  EXPECT_EQ(Call(unknown).error().field(), "sensor_ids");
  EXPECT_EQ(Call(Compare("linear-tunnel", 1e6)).error().field(), "time_shift_s");
}

TEST_F(AnalysisTest, TheDifferenceSectionOfACopyLitLaterIsTheDelaysRise) {
  v1::Envelope e;
  auto* r = e.mutable_difference_request();
  r->set_experiment_a("linear-tunnel");
  r->set_experiment_b("linear-later");
  r->set_field("temperature");
  r->mutable_plane()->set_axis(v1::AXIS_Y);
  r->mutable_plane()->set_position_m(0);
  r->set_nu(13);
  r->set_nv(5);
  r->set_since_ignition_s(12);
  r->set_method("pile");
  const v1::Envelope reply = Call(e);
  ASSERT_TRUE(reply.has_difference_reply()) << reply.error().message();
  const auto& d = reply.difference_reply();
  EXPECT_EQ(d.grid().nx(), 13);
  EXPECT_EQ(d.grid().ny(), 1);
  EXPECT_EQ(d.grid().nz(), 5);
  EXPECT_EQ(d.time_b_s(), 22.0);
  for (float v : d.difference()) EXPECT_NEAR(v, -1.0, 1e-3);
  EXPECT_NEAR(d.max_abs_difference(), 1.0, 1e-3);
  r->set_nu(1);
  EXPECT_EQ(Call(e).error().field(), "nu");
}

TEST_F(AnalysisTest, TheMetadataCarriesTheIgnitionTime) {
  v1::Envelope e;
  e.mutable_get_metadata_request()->set_experiment("linear-later");
  EXPECT_EQ(Call(e).get_metadata_reply().ignition_s(), 10.0);
  e.mutable_get_metadata_request()->set_experiment("linear-tunnel");
  EXPECT_EQ(Call(e).get_metadata_reply().ignition_s(), 0.0);  // the first sample
}

}  // namespace
}  // namespace ts::service
