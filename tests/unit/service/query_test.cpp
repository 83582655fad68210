// The query requests through Service::Handle: each reply equals the core's answer for the same
// inputs (computed here from the stored experiment), and each error names its request field.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "linear_store_test.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"
#include "ts/service/query_limits.h"
#include "ts/service/service.h"

namespace ts::service {
namespace {

namespace v1 = ::tunnelsight::v1;
using testing::LinearExperiment;

void Set(v1::Vec3* v, const core::Vec3& p) {
  v->set_x(p.x);
  v->set_y(p.y);
  v->set_z(p.z);
}

core::Vec3 Get(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

class QueryTest : public testing::LinearStoreTest {
 protected:
  void SetUp() override {
    LinearStoreTest::SetUp();
    if (HasFatalFailure()) return;
    ServiceOptions options;
    options.connections = [] { return std::size_t{3}; };
    service_ = std::make_unique<Service>(*store_, options);
  }

  v1::Envelope Call(v1::Envelope request) {
    request.set_request_id(7);
    return service_->Handle(request);
  }
  // The core's model of a stored experiment, as a client of the core would build it.
  core::FieldModel Model(const std::string& name,
                         core::InterpolationMethod method = core::kDefaultInterpolationMethod) {
    loaded_ = std::make_unique<core::Experiment>(store_->Load(name).value());
    core::FieldModelOptions options;
    options.method = method;
    return core::FieldModel::Create(*loaded_, options).value();
  }
  static v1::Envelope Probe(std::vector<core::Vec3> points, std::vector<std::string> fields = {"temperature"}) {
    v1::Envelope e;
    auto* r = e.mutable_probe_request();
    r->set_experiment("linear-tunnel");
    r->set_time_s(12.5);
    for (const auto& f : fields) r->add_fields(f);
    for (const auto& p : points) Set(r->add_points(), p);
    return e;
  }
  static v1::Envelope Dose(std::vector<core::Vec3> points, std::optional<double> speed = 1.5) {
    v1::Envelope e;
    auto* r = e.mutable_dose_request();
    r->set_experiment("linear-tunnel");
    for (const auto& p : points) Set(r->add_waypoints()->mutable_position_m(), p);
    if (speed) r->set_speed_m_s(*speed);
    return e;
  }
  static v1::Envelope Sweep(double from, double to, double every) {
    v1::Envelope e;
    auto* r = e.mutable_sweep_request();
    r->set_experiment("linear-tunnel");
    Set(r->add_waypoints()->mutable_position_m(), {20, 0, 2});
    Set(r->add_waypoints()->mutable_position_m(), {60, 0, 2});
    r->set_speed_m_s(2);
    r->set_from_s(from);
    r->set_to_s(to);
    r->set_every_s(every);
    return e;
  }
  // LinearExperiment 150 degC hotter, so that walks near x = 70 reach both dose levels.
  void ImportHot() {
    core::Experiment hot = LinearExperiment("hot");
    for (auto& s : hot.sensors)
      if (s.quantity == core::Quantity::kTemperature)
        for (auto& v : s.series.values) v += 150.0f;
    ASSERT_TRUE(store_->Import(hot).ok());
  }
  static void ExpectError(const v1::Envelope& reply, v1::ErrorCode code, const std::string& field,
                          const std::string& text) {
    ASSERT_TRUE(reply.has_error()) << reply.ShortDebugString().substr(0, 300);
    EXPECT_EQ(reply.error().code(), code) << reply.error().message();
    EXPECT_EQ(reply.error().field(), field) << reply.error().message();
    EXPECT_NE(reply.error().message().find(text), std::string::npos) << reply.error().message();
  }

  std::unique_ptr<Service> service_;
  std::unique_ptr<core::Experiment> loaded_;
};

TEST_F(QueryTest, ProbeReplyEqualsTheCoreAnswer) {
  const std::vector<core::Vec3> points{{12, 0, 1.5}, {55, 3, 4}, {99, -4, 6}};
  auto request = Probe(points, {"temperature", "co", "visibility"});
  request.mutable_probe_request()->set_method("idw");
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_probe_reply()) << reply.ShortDebugString();
  const core::Field fields[] = {core::Field::kTemperature, core::Field::kCo, core::Field::kVisibility};
  const core::PointValues expected =
      Model("linear-tunnel", core::InterpolationMethod::kIdw).At(12.5, fields, points).value();
  const auto& r = reply.probe_reply();
  EXPECT_EQ(r.time_s(), 12.5);
  ASSERT_EQ(r.fields_size(), 3);
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(r.fields(f).name(), core::FieldName(fields[f]));
    EXPECT_EQ(r.fields(f).unit(), core::FieldUnit(fields[f]));
    EXPECT_EQ(std::vector<double>(r.fields(f).values().begin(), r.fields(f).values().end()),
              expected[static_cast<std::size_t>(f)]);
  }
}

TEST_F(QueryTest, VisibilityReplyEqualsTheCoreAnswer) {
  for (double step : {0.0, 0.25}) {
    v1::Envelope e;
    auto* r = e.mutable_visibility_request();
    r->set_experiment("linear-tunnel");
    r->set_time_s(20);
    Set(r->mutable_from_m(), {60, 0, 5});
    Set(r->mutable_direction(), {-2, 0.1, 0});
    r->set_fixed_step_m(step);
    const v1::Envelope reply = Call(e);
    ASSERT_TRUE(reply.has_visibility_reply()) << reply.ShortDebugString();
    core::VisibilityOptions options;
    options.fixed_step_m = step;
    const core::VisibilityAnswer expected =
        core::QueryVisibility(Model("linear-tunnel"), 20, {60, 0, 5}, {-2, 0.1, 0}, options).value();
    const auto& v = reply.visibility_reply();
    EXPECT_EQ(v.distance_m(), expected.ray.distance_m);
    EXPECT_EQ(v.reason(), core::RayEndName(expected.ray.reason));
    EXPECT_EQ(Get(v.end_m()), expected.ray.end);
    EXPECT_EQ(v.optical_depth(), expected.ray.optical_depth);
    EXPECT_EQ(v.full_scale(), expected.scaled_to_full);
  }
}

TEST_F(QueryTest, DoseReplyEqualsTheCoreAnswerStepByStep) {
  auto request = Dose({{20, 0, 5}, {80, 1, 5}}, 0.5);
  request.mutable_dose_request()->set_start_time_s(2);
  request.mutable_dose_request()->set_mode("fds");
  request.mutable_dose_request()->set_activity("heavy");
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_dose_reply()) << reply.ShortDebugString().substr(0, 300);

  core::DoseQuery q;
  q.route = {{{20, 0, 5}, {}}, {{80, 1, 5}, {}}};
  q.speed_m_s = 0.5;
  q.start_time_s = 2;
  q.dose.mode = core::DoseMode::kFds;
  q.dose.activity = core::Activity::kHeavy;
  const core::DoseAnswer expected = core::QueryRouteDose(Model("linear-tunnel"), q).value();
  const auto& d = reply.dose_reply();
  EXPECT_EQ(d.totals().fed(), expected.dose.total.fed());
  EXPECT_EQ(d.totals().gas(), expected.dose.total.gas);
  EXPECT_EQ(d.totals().co2(), expected.dose.total.co2);
  EXPECT_EQ(d.totals().heat(), expected.dose.total.heat);
  EXPECT_EQ(d.totals().governing(), core::DoseFactorName(expected.dose.total.governing()));
  EXPECT_EQ(d.has_fed_0_3(), expected.dose.fed_0_3.has_value());
  EXPECT_EQ(d.has_fed_1(), expected.dose.fed_1.has_value());
  EXPECT_EQ(d.full_scale_time(), expected.full_scale_time);
  ASSERT_EQ(static_cast<std::size_t>(d.steps_size()), expected.dose.steps.size());
  ASSERT_GT(d.steps_size(), 100);
  for (std::size_t i = 0; i < expected.dose.steps.size(); ++i) {
    const v1::DoseStep& got = d.steps(static_cast<int>(i));
    const core::DoseStep& want = expected.dose.steps[i];
    ASSERT_EQ(got.time_s(), want.at.time_s) << i;
    ASSERT_EQ(Get(got.position_m()), want.at.position) << i;
    ASSERT_EQ(got.temperature_c(), want.conditions.temperature_c) << i;
    ASSERT_EQ(got.o2_pct(), want.conditions.o2_pct) << i;
    ASSERT_EQ(got.co_ppm(), want.conditions.co_ppm) << i;
    ASSERT_EQ(got.co2_pct(), want.conditions.co2_pct) << i;
    ASSERT_EQ(got.optical_density_per_m(), want.conditions.optical_density_per_m) << i;
    ASSERT_EQ(got.visibility_m(), want.conditions.visibility_m) << i;
    ASSERT_EQ(got.fed_gas(), want.dose.gas) << i;
    ASSERT_EQ(got.fed_co2(), want.dose.co2) << i;
    ASSERT_EQ(got.fed_heat(), want.dose.heat) << i;
    ASSERT_EQ(got.fed(), want.dose.fed()) << i;
  }
}

TEST_F(QueryTest, DoseCrossingsArePlacedWhereTheCoreFindsThem) {
  // Standing next to the hottest sensor for a long time reaches both levels.
  ImportHot();
  v1::Envelope e;
  auto* r = e.mutable_dose_request();
  r->set_experiment("hot");
  for (double t : {0.0, 1800.0}) {
    auto* w = r->add_waypoints();
    Set(w->mutable_position_m(), {70, 0, 5});
    w->set_time_s(t);
  }
  const v1::Envelope reply = Call(e);
  ASSERT_TRUE(reply.has_dose_reply()) << reply.ShortDebugString().substr(0, 300);
  core::DoseQuery q;
  q.route = {{{70, 0, 5}, 0.0}, {{70, 0, 5}, 1800.0}};
  const core::DoseAnswer expected = core::QueryRouteDose(Model("hot"), q).value();
  ASSERT_TRUE(expected.dose.fed_0_3 && expected.dose.fed_1);
  ASSERT_TRUE(reply.dose_reply().has_fed_0_3() && reply.dose_reply().has_fed_1());
  EXPECT_EQ(reply.dose_reply().fed_0_3().time_s(), expected.dose.fed_0_3->time_s);
  EXPECT_EQ(Get(reply.dose_reply().fed_1().position_m()), expected.dose.fed_1->position);
  EXPECT_EQ(reply.dose_reply().fed_1().time_s(), expected.dose.fed_1->time_s);
}

TEST_F(QueryTest, DoseWithoutAStartTimeLeavesAtTheStartOfTheRecord) {
  core::Experiment late = LinearExperiment("late");
  for (auto& s : late.sensors)
    for (auto& t : s.series.times_s) t += 100;
  ASSERT_TRUE(store_->Import(late).ok());
  auto request = Dose({{20, 0, 2}, {30, 0, 2}});
  request.mutable_dose_request()->set_experiment("late");
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_dose_reply()) << reply.ShortDebugString().substr(0, 300);
  EXPECT_EQ(reply.dose_reply().steps(0).time_s(), 100.0);
}

TEST_F(QueryTest, SweepReplyEqualsTheCoreAnswer) {
  ImportHot();
  auto request = Sweep(0, 30, 7.5);
  request.mutable_sweep_request()->set_experiment("hot");
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_sweep_reply()) << reply.ShortDebugString();
  core::DoseQuery q;
  q.route = {{{20, 0, 2}, {}}, {{60, 0, 2}, {}}};
  q.speed_m_s = 2;
  const core::SweepAnswer expected = core::QuerySweep(Model("hot"), q, 0, 30, 7.5).value();
  ASSERT_TRUE(expected.departures.back().t_fed_0_3_s.has_value());  // the comparison covers crossing times
  const auto& s = reply.sweep_reply();
  ASSERT_EQ(static_cast<std::size_t>(s.departures_size()), expected.departures.size());
  EXPECT_EQ(s.departures_size(), 5);
  for (std::size_t i = 0; i < expected.departures.size(); ++i) {
    const auto& got = s.departures(static_cast<int>(i));
    EXPECT_EQ(got.start_s(), expected.departures[i].start_s);
    ASSERT_EQ(got.has_t_fed_0_3_s(), expected.departures[i].t_fed_0_3_s.has_value());
    ASSERT_EQ(got.has_t_fed_1_s(), expected.departures[i].t_fed_1_s.has_value());
    if (got.has_t_fed_0_3_s()) {
      EXPECT_EQ(got.t_fed_0_3_s(), *expected.departures[i].t_fed_0_3_s);
    }
    if (got.has_t_fed_1_s()) {
      EXPECT_EQ(got.t_fed_1_s(), *expected.departures[i].t_fed_1_s);
    }
  }
  ASSERT_EQ(s.has_latest_safe_start_s(), expected.latest_safe_start_s.has_value());
  if (expected.latest_safe_start_s) {
    EXPECT_EQ(s.latest_safe_start_s(), *expected.latest_safe_start_s);
  }
}

TEST_F(QueryTest, SensorSeriesIsTheStoredSeriesWithDropoutsAsNaN) {
  core::Experiment e = LinearExperiment("gappy");
  e.sensors[4].series.values[2] = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(store_->Import(e).ok());
  v1::Envelope request;
  request.mutable_sensor_series_request()->set_experiment("gappy");
  request.mutable_sensor_series_request()->set_sensor_id(e.sensors[4].id);
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_sensor_series_reply()) << reply.ShortDebugString();
  const auto& s = reply.sensor_series_reply();
  EXPECT_EQ(s.id(), "TC_40_3");
  EXPECT_EQ(s.kind(), "thermocouple");
  EXPECT_EQ(s.quantity(), "temperature");
  EXPECT_EQ(s.unit(), "C");
  EXPECT_EQ(Get(s.position_m()), (core::Vec3{40, 0, 3}));
  EXPECT_EQ(std::vector<double>(s.times_s().begin(), s.times_s().end()), e.sensors[4].series.times_s);
  ASSERT_EQ(s.values_size(), 4);
  EXPECT_EQ(s.values(1), e.sensors[4].series.values[1]);
  EXPECT_TRUE(std::isnan(s.values(2)));
}

TEST_F(QueryTest, ServerStatusCountsExperimentsConnectionsAndRequests) {
  Call(Probe({{10, 0, 1}}));
  v1::Envelope request;
  request.mutable_server_status_request();
  const v1::Envelope reply = Call(request);
  ASSERT_TRUE(reply.has_server_status_reply()) << reply.ShortDebugString();
  const auto& s = reply.server_status_reply();
  EXPECT_EQ(s.server_version().rfind("tunnelsight-server/", 0), 0u) << s.server_version();
  EXPECT_GE(s.uptime_s(), 0.0);
  EXPECT_EQ(s.experiments(), 1);
  ASSERT_TRUE(s.has_connections());
  EXPECT_EQ(s.connections(), 3);
  EXPECT_EQ(s.requests_served(), 2u);
}

TEST_F(QueryTest, ServerStatusLeavesOutConnectionsWhenNotCounted) {
  Service plain(*store_);
  v1::Envelope request;
  request.mutable_server_status_request();
  EXPECT_FALSE(plain.Handle(request).server_status_reply().has_connections());
}

TEST_F(QueryTest, UnknownExperimentNamesTheExperimentForEveryQuery) {
  std::vector<v1::Envelope> requests{Probe({{10, 0, 1}}), Dose({{10, 0, 1}}), Sweep(0, 10, 5)};
  v1::Envelope visibility;
  visibility.mutable_visibility_request();
  v1::Envelope series;
  series.mutable_sensor_series_request()->set_sensor_id("TC_10_1");
  requests.push_back(visibility);
  requests.push_back(series);
  requests[0].mutable_probe_request()->set_experiment("nope");
  requests[1].mutable_dose_request()->set_experiment("nope");
  requests[2].mutable_sweep_request()->set_experiment("nope");
  requests[3].mutable_visibility_request()->set_experiment("nope");
  requests[4].mutable_sensor_series_request()->set_experiment("nope");
  for (const auto& r : requests) ExpectError(Call(r), v1::ERROR_CODE_NOT_FOUND, "experiment", "'nope'");
}

TEST_F(QueryTest, UnknownFieldNamesFields) {
  ExpectError(Call(Probe({{10, 0, 1}}, {"temperature", "humidity"})), v1::ERROR_CODE_INVALID_ARGUMENT, "fields",
              "'humidity'");
  ExpectError(Call(Probe({{10, 0, 1}}, {})), v1::ERROR_CODE_INVALID_ARGUMENT, "fields", "no field");
}

TEST_F(QueryTest, UnknownMethodNamesMethod) {
  auto probe = Probe({{10, 0, 1}});
  probe.mutable_probe_request()->set_method("kriging");
  ExpectError(Call(probe), v1::ERROR_CODE_INVALID_ARGUMENT, "method", "'kriging'");
  auto dose = Dose({{10, 0, 1}, {20, 0, 1}});
  dose.mutable_dose_request()->set_method("nearest");
  ExpectError(Call(dose), v1::ERROR_CODE_INVALID_ARGUMENT, "method", "'nearest'");
}

TEST_F(QueryTest, PointOutsideTheTunnelNamesPointsAndWaypoints) {
  ExpectError(Call(Probe({{10, 0, 1}, {10, 0, 7}})), v1::ERROR_CODE_INVALID_ARGUMENT, "points",
              "point 2 (10, 0, 7) is outside the tunnel");
  ExpectError(Call(Dose({{10, 0, 1}, {101, 0, 1}})), v1::ERROR_CODE_INVALID_ARGUMENT, "waypoints",
              "waypoint 2 (101, 0, 1) is outside the tunnel");
  v1::Envelope v;
  v.mutable_visibility_request()->set_experiment("linear-tunnel");
  Set(v.mutable_visibility_request()->mutable_from_m(), {10, 5, 1});
  Set(v.mutable_visibility_request()->mutable_direction(), {1, 0, 0});
  ExpectError(Call(v), v1::ERROR_CODE_INVALID_ARGUMENT, "from_m", "outside the tunnel");
}

TEST_F(QueryTest, BadVisibilityParametersNameTheirFields) {
  v1::Envelope v;
  auto* r = v.mutable_visibility_request();
  r->set_experiment("linear-tunnel");
  Set(r->mutable_from_m(), {10, 0, 1});
  ExpectError(Call(v), v1::ERROR_CODE_INVALID_ARGUMENT, "direction", "non-zero");
  Set(r->mutable_direction(), {1, 0, 0});
  r->set_fixed_step_m(-1);
  ExpectError(Call(v), v1::ERROR_CODE_INVALID_ARGUMENT, "fixed_step_m", "fixed_step_m");
  r->set_fixed_step_m(0);
  r->set_time_s(std::nan(""));
  ExpectError(Call(v), v1::ERROR_CODE_INVALID_ARGUMENT, "time_s", "finite");
}

// Found by fuzzing (tests/fuzz, target service): this step never advanced the ray, and the request
// held its worker thread forever.
TEST_F(QueryTest, FixedStepTooShortForTheRayIsResourceExhaustedNamingFixedStep) {
  v1::Envelope v;
  auto* r = v.mutable_visibility_request();
  r->set_experiment("linear-tunnel");
  r->set_time_s(20);
  Set(r->mutable_from_m(), {60, 0, 5});
  Set(r->mutable_direction(), {1, 0, 0});
  r->set_fixed_step_m(std::bit_cast<double>(std::uint64_t{0x29e0000000000000}));  // 5.45e-107 m
  ExpectError(Call(v), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "fixed_step_m", "steps");
  r->set_fixed_step_m(0.01);
  EXPECT_TRUE(Call(v).has_visibility_reply());
}

TEST_F(QueryTest, TooManyPointsIsResourceExhaustedNamingPoints) {
  ExpectError(Call(Probe(std::vector<core::Vec3>(kMaxProbePoints + 1, {10, 0, 1}))), v1::ERROR_CODE_RESOURCE_EXHAUSTED,
              "points", "10001 points");
  EXPECT_TRUE(Call(Probe(std::vector<core::Vec3>(kMaxProbePoints, {10, 0, 1}))).has_probe_reply());
}

TEST_F(QueryTest, RouteTooLongIsResourceExhaustedNamingWaypoints) {
  ExpectError(Call(Dose(std::vector<core::Vec3>(kMaxRouteWaypoints + 1, {10, 0, 1}))),
              v1::ERROR_CODE_RESOURCE_EXHAUSTED, "waypoints", "100001 waypoints");
  // Few waypoints, but a walk of more sub-steps than allowed (one per second at most).
  v1::Envelope e;
  auto* r = e.mutable_dose_request();
  r->set_experiment("linear-tunnel");
  for (double t : {0.0, static_cast<double>(kMaxRouteSteps) + 10}) {
    auto* w = r->add_waypoints();
    Set(w->mutable_position_m(), {10, 0, 1});
    w->set_time_s(t);
  }
  ExpectError(Call(e), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "waypoints", "sub-steps");
}

TEST_F(QueryTest, BadWalksNameTheirFields) {
  ExpectError(Call(Dose({})), v1::ERROR_CODE_INVALID_ARGUMENT, "waypoints", "no waypoints");
  ExpectError(Call(Dose({{10, 0, 1}, {20, 0, 1}}, std::nullopt)), v1::ERROR_CODE_INVALID_ARGUMENT, "waypoints",
              "waypoint 1 has no time_s");
  ExpectError(Call(Dose({{10, 0, 1}}, -1.0)), v1::ERROR_CODE_INVALID_ARGUMENT, "speed_m_s", "positive");
  for (const char* field : {"mode", "activity", "rule"}) {
    auto dose = Dose({{10, 0, 1}, {20, 0, 1}});
    auto* r = dose.mutable_dose_request();
    const std::string f = field;
    (f == "mode" ? r->mutable_mode() : f == "activity" ? r->mutable_activity() : r->mutable_rule())->assign("bogus");
    ExpectError(Call(dose), v1::ERROR_CODE_INVALID_ARGUMENT, f, "unknown " + f + " 'bogus'");
  }
  v1::Envelope backwards;
  auto* r = backwards.mutable_dose_request();
  r->set_experiment("linear-tunnel");
  for (double t : {10.0, 5.0}) {
    auto* w = r->add_waypoints();
    Set(w->mutable_position_m(), {10, 0, 1});
    w->set_time_s(t);
  }
  ExpectError(Call(backwards), v1::ERROR_CODE_INVALID_ARGUMENT, "waypoints", "goes backwards");
}

TEST_F(QueryTest, BadSweepsNameTheirFields) {
  ExpectError(Call(Sweep(0, 30, 0)), v1::ERROR_CODE_INVALID_ARGUMENT, "every_s", "every_s");
  ExpectError(Call(Sweep(30, 0, 1)), v1::ERROR_CODE_INVALID_ARGUMENT, "to_s", "before");
  ExpectError(Call(Sweep(0, static_cast<double>(kMaxSweepDepartures), 1)), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "every_s",
              "10000 departures");
  auto no_speed = Sweep(0, 30, 10);
  no_speed.mutable_sweep_request()->clear_speed_m_s();
  ExpectError(Call(no_speed), v1::ERROR_CODE_INVALID_ARGUMENT, "speed_m_s", "speed");
}

TEST_F(QueryTest, SweepOverItsSubStepLimitIsRefusedAndOneAtItIsWalked) {
  // Sweep(0, 30, 7.5) walks the same route five times.
  const v1::Envelope dose = Call(Dose({{20, 0, 2}, {60, 0, 2}}, 2));
  ASSERT_TRUE(dose.has_dose_reply()) << dose.ShortDebugString().substr(0, 300);
  const auto steps = static_cast<std::size_t>(dose.dose_reply().steps_size());
  ServiceOptions options;
  options.max_sweep_steps = 5 * steps;
  v1::Envelope at_limit = Sweep(0, 30, 7.5);
  at_limit.set_request_id(7);
  EXPECT_TRUE(Service(*store_, options).Handle(at_limit).has_sweep_reply());
  options.max_sweep_steps = 5 * steps - 1;
  ExpectError(Service(*store_, options).Handle(at_limit), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "every_s",
              "5 departures of " + std::to_string(steps) + " sub-steps");
}

// Found by the service fuzz target: a departure step far finer than the rounding slack at the end
// once made the sweep walk for ever (every 8e-220 s up to 1e-9 s past to_s).
TEST_F(QueryTest, SweepWithATinySpanAndAFinerStepWalksOnce) {
  const v1::Envelope reply = Call(Sweep(0, 4.94065645841247e-324, 8.299356994227098e-220));
  ASSERT_TRUE(reply.has_sweep_reply()) << reply.ShortDebugString().substr(0, 300);
  ASSERT_EQ(reply.sweep_reply().departures_size(), 1);
  EXPECT_EQ(reply.sweep_reply().departures(0).start_s(), 0);
}

TEST_F(QueryTest, SweepEndingAWholeNumberOfStepsAfterItsStartDepartsAtItsEnd) {
  const v1::Envelope reply = Call(Sweep(0, 0.3, 0.1));  // 0.3 / 0.1 is 2.9999999999999996
  ASSERT_TRUE(reply.has_sweep_reply()) << reply.ShortDebugString().substr(0, 300);
  ASSERT_EQ(reply.sweep_reply().departures_size(), 4);
  EXPECT_EQ(reply.sweep_reply().departures(3).start_s(), 0.3);
}

TEST_F(QueryTest, SweepOfALongRouteFromEverySecondIsRefusedByDefault) {
  // 200 crossings of 80 m, every second for 20 minutes: far beyond the default limit.
  v1::Envelope request = Sweep(0, 1200, 1);
  auto* r = request.mutable_sweep_request();
  r->clear_waypoints();
  for (int i = 0; i < 200; ++i) Set(r->add_waypoints()->mutable_position_m(), {i % 2 == 0 ? 10.0 : 90.0, 0, 2});
  ExpectError(Call(request), v1::ERROR_CODE_RESOURCE_EXHAUSTED, "every_s",
              "limit of " + std::to_string(core::kMaxSweepSteps) + " sub-steps");
}

TEST_F(QueryTest, UnknownSensorNamesSensorId) {
  v1::Envelope request;
  request.mutable_sensor_series_request()->set_experiment("linear-tunnel");
  request.mutable_sensor_series_request()->set_sensor_id("TC_99");
  ExpectError(Call(request), v1::ERROR_CODE_NOT_FOUND, "sensor_id", "no sensor 'TC_99'");
}

TEST_F(QueryTest, BuildsOneModelPerExperimentAndMethod) {
  Call(Probe({{10, 0, 1}}));
  Call(Dose({{10, 0, 1}, {20, 0, 1}}));
  auto idw = Probe({{10, 0, 1}});
  idw.mutable_probe_request()->set_method("idw");
  Call(idw);
  Call(idw);
  EXPECT_EQ(service_->models().builds(), 2u);
  EXPECT_EQ(service_->models().size(), 2u);
}

TEST_F(QueryTest, ProbeFieldsSayWhereTheirValuesComeFrom) {
  const v1::Envelope reply = Call(Probe({{40, 0, 4}}, {"temperature", "co", "co2", "co_error"}));
  ASSERT_TRUE(reply.has_probe_reply()) << reply.ShortDebugString();
  const auto& r = reply.probe_reply();
  EXPECT_EQ(r.fields(0).source(), "interpolated");
  EXPECT_EQ(r.fields(1).source(), "measured");  // the CO_40 analyser
  EXPECT_EQ(r.fields(2).source(), "derived-default");
  EXPECT_EQ(r.fields(3).name(), "co_error");
  EXPECT_EQ(r.fields(3).unit(), "ppm");
}

TEST_F(QueryTest, ADoseWithBandSigmasHasABandAroundTheExpectedDose) {
  v1::Envelope e = Dose({{20, 0, 2}, {80, 0, 2}});
  e.mutable_dose_request()->set_band_sigmas(1);
  const v1::Envelope reply = Call(e);
  ASSERT_TRUE(reply.has_dose_reply()) << reply.ShortDebugString().substr(0, 300);
  const auto& d = reply.dose_reply();
  ASSERT_TRUE(d.has_band());
  EXPECT_EQ(d.band().sigmas(), 1);
  EXPECT_LE(d.band().low().fed(), d.totals().fed());
  EXPECT_GE(d.band().high().fed(), d.totals().fed());
  EXPECT_FALSE(Call(Dose({{20, 0, 2}, {80, 0, 2}})).dose_reply().has_band());
}

TEST_F(QueryTest, ANegativeBandIsRefusedNamingItsField) {
  v1::Envelope e = Dose({{20, 0, 2}, {80, 0, 2}});
  e.mutable_dose_request()->set_band_sigmas(-1);
  ExpectError(Call(e), v1::ERROR_CODE_INVALID_ARGUMENT, "band_sigmas", "band_sigmas");
}

TEST_F(QueryTest, ASweepWithABandGivesEachDepartureItsEarliestCrossings) {
  ImportHot();
  v1::Envelope e = Sweep(0, 20, 10);
  e.mutable_sweep_request()->set_experiment("hot");
  e.mutable_sweep_request()->set_band_sigmas(2);
  const v1::Envelope reply = Call(e);
  ASSERT_TRUE(reply.has_sweep_reply()) << reply.ShortDebugString().substr(0, 300);
  EXPECT_TRUE(reply.sweep_reply().band());
  for (const auto& d : reply.sweep_reply().departures())
    if (d.has_t_fed_0_3_s()) {
      ASSERT_TRUE(d.has_earliest_t_fed_0_3_s());
      EXPECT_LE(d.earliest_t_fed_0_3_s(), d.t_fed_0_3_s());
    }
}

}  // namespace
}  // namespace ts::service
